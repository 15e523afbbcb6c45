// GLSL of the GL renderer. The traversal and the shading mirror CpuTraversal.cpp and
// CpuShading.cpp (in float instead of double); keep them in step.

#include "GlShaders.hpp"

#include <algorithm>
#include <bit>

namespace strata::render::detail {

namespace {
std::string header(const std::vector<std::string>& defines) {
    std::string s = "#version 450 core\n";
    for (const auto& d : defines) s += "#define " + d + " 1\n";
    s += "#define MAX_PLANES " + std::to_string(kMaxPlanes) + "\n";
    return s;
}

// Uniforms both passes share: the camera.
const char* kCamera = R"(
uniform vec3 eye;
uniform vec3 camForward;
uniform vec3 camRight;
uniform vec3 camUp;
uniform vec2 tanHalf;   // x, y
uniform vec2 viewport;  // width, height in pixels

// Ray through image point (px, py), py measured down from the top row.
vec3 rayDir(vec2 p) {
    float sx = (2.0 * p.x / viewport.x - 1.0) * tanHalf.x;
    float sy = (1.0 - 2.0 * p.y / viewport.y) * tanHalf.y;
    return normalize(camForward + sx * camRight + sy * camUp);
}
// Image coordinates (row 0 at the top) of this fragment's centre.
vec2 imagePixel() { return vec2(gl_FragCoord.x, viewport.y - gl_FragCoord.y); }
)";

const char* kRayCommon = R"(
layout(std430, binding = 0) readonly buffer CellTopBuf { float cellTop[]; };
layout(std430, binding = 1) readonly buffer ShadeBuf { vec4 shade[]; }; // rgb, sigma (< 0: opaque)
#ifdef STRATA_BOREHOLES
layout(std430, binding = 2) readonly buffer FlagBuf { uint flagWords[]; }; // 4 cells per word
uniform float contextOpacity;
#endif
uniform vec3 boxHi;
uniform vec2 cellSize;
uniform ivec2 gridSize;
uniform float zScale;
uniform float stepLength;
#ifdef STRATA_CUTAWAY
uniform vec3 cutawayHalf;
#endif
#ifdef STRATA_SECTIONS
uniform int planeCount;
uniform vec3 planePoint[MAX_PLANES];
uniform vec3 planeNormal[MAX_PLANES];
#endif

layout(location = 0) out vec4 outColour;
layout(location = 1) out float outDepth;

const float INF = 1.0 / 0.0;
const float OPAQUE_ALPHA = 0.999;

vec3 accRgb = vec3(0.0);
float accAlpha = 0.0;
float accDepth = INF;

#ifdef STRATA_DRAPE
uniform sampler2D drapeTex;  // premultiplied RGBA8, row 0 south, bilinear, clamped to edge
uniform vec2 drapeOrigin;    // local coordinates of the image's south-west corner
uniform vec2 drapeSize;      // extent, local metres
uniform ivec2 drapePixels;
uniform float drapeBlend;

vec3 draped(vec3 base, vec2 xy) {
    vec2 uv = (xy - drapeOrigin) / drapeSize;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return base;
    ivec2 px = clamp(ivec2(floor(uv * vec2(drapePixels))), ivec2(0), drapePixels - 1);
    if (texelFetch(drapeTex, px, 0).a == 0.0) return base; // a pixel without data
    vec4 c = texture(drapeTex, uv);
    return mix(base, c.rgb / c.a, drapeBlend);
}
#endif

// The vector element this pixel's ray meets (opaque: the ray ends there), if any.
float vecT = INF;
vec3 vecRgb = vec3(0.0);
#ifdef STRATA_VECTORS
uniform sampler2D vectorTex; // per pixel: distance, r, g, b (row 0 at the top; see texel())
#endif

void hitVector() {
    if (vecT == INF) return;
    if (accDepth == INF) accDepth = vecT;
    accRgb += (1.0 - accAlpha) * vecRgb;
    accAlpha = 1.0;
    vecT = INF;
}

// Colour rgb with extinction sigma over [ta, tb]; a vector element inside cuts it there.
void addColour(vec3 rgb, float sigma, float factor, float ta, float tb, float realPerT) {
    if (ta >= vecT) { hitVector(); return; }
    float te = min(tb, vecT);
    float realLen = (te - ta) * realPerT;
    if (sigma != 0.0 && factor != 0.0 && realLen > 0.0) {
        float a = (sigma < 0.0 ? 1.0 : 1.0 - exp(-sigma * realLen)) * factor;
        if (accDepth == INF) accDepth = ta;
        accRgb += (1.0 - accAlpha) * a * rgb;
        accAlpha += (1.0 - accAlpha) * a;
    }
    if (tb >= vecT) hitVector();
}

// Interval colour m over [ta, tb]; `topFace`: entered through the stack's top, where a draped
// image shows.
void addSegment(uint m, float factor, float ta, float tb, float realPerT, bool topFace, vec3 o,
                vec3 d) {
    vec4 s = shade[m];
#ifdef STRATA_DRAPE
    if (topFace && s.w != 0.0) {
        vec3 p = o + d * ta;
        addColour(draped(s.rgb, p.xy), s.w, factor, ta, tb, realPerT);
        return;
    }
#endif
    addColour(s.rgb, s.w, factor, ta, tb, realPerT);
}

// Highest top of cell c, exaggerated, without reading its stack.
float cellTopOf(uint c) { return cellTop[c] * zScale; }

float cellFactor(uint c) {
#ifdef STRATA_BOREHOLES
    uint f = (flagWords[c >> 2] >> ((c & 3u) * 8u)) & 1u;
    return f != 0u ? 1.0 : contextOpacity;
#else
    return 1.0;
#endif
}

bool clipRay(vec3 o, vec3 d, out float t0, out float t1) {
    t0 = 0.0;
    t1 = INF;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < 0.0 || o[a] > boxHi[a]) return false;
            continue;
        }
        float ta = (0.0 - o[a]) / d[a], tb = (boxHi[a] - o[a]) / d[a];
        t0 = max(t0, min(ta, tb));
        t1 = min(t1, max(ta, tb));
    }
#ifdef STRATA_SECTIONS
    for (int p = 0; p < planeCount; ++p) {
        float dn = dot(d, planeNormal[p]), s0 = dot(o - planePoint[p], planeNormal[p]);
        if (dn == 0.0) {
            if (s0 > 0.0) return false;
            continue;
        }
        float t = -s0 / dn;
        if (dn > 0.0) t1 = min(t1, t); else t0 = max(t0, t);
    }
#endif
    return t0 < t1;
}

)";

// The stacks of a StackGrid: per-cell tops for skipping empty space and the tile buffers.
const char* kGridStacks = R"(
uniform uint tileFirstRow[TILE_COUNT];
uniform uint tileMatBase[TILE_COUNT];
uniform uint tileTopBase[TILE_COUNT];

uint tileOf(uint j) {
    uint t = uint(TILE_COUNT) - 1u;
    while (t > 0u && tileFirstRow[t] > j) --t;
    return t;
}

// Stack of cell (i, j): [first, end) word indices of its tops; materials at matBase + k / 2.
struct Stack { uint tile; uint first; uint n; };

Stack stackOf(uint i, uint j) {
    Stack s;
    s.tile = tileOf(j);
    uint local = (j - tileFirstRow[s.tile]) * uint(gridSize.x) + i;
    s.first = tileWord(s.tile, local);
    s.n = tileWord(s.tile, local + 1u) - s.first;
    return s;
}
float topOf(Stack s, uint k) {
    return uintBitsToFloat(tileWord(s.tile, tileTopBase[s.tile] + s.first + k)) * zScale;
}
uint materialOf(Stack s, uint k) {
    uint idx = s.first + k;
    return (tileWord(s.tile, tileMatBase[s.tile] + (idx >> 1)) >> ((idx & 1u) * 16u)) & 0xffffu;
}
)";

// A QuadStack read as it is (thesis 7.3): the records of quadstack/QuadStackUpload.hpp and the
// compressed heightfield pool, decoded as HeightfieldPool::at does (HeightfieldCodec.cpp; keep
// the two in step), except that blocks are found in row-major order.
const char* kQuadStack = R"(
layout(std430, binding = 3) readonly buffer QsNodeBuf { uvec4 qsNode[]; };   // child, eff, count, top
layout(std430, binding = 4) readonly buffer QsEffBuf { uint qsEff[]; };
layout(std430, binding = 5) readonly buffer QsEntryBuf { uvec4 qsEntry[]; }; // material, field, min, max
layout(std430, binding = 6) readonly buffer QsFieldBuf { uvec4 qsField[]; }; // header, i0, j0, 0
layout(std430, binding = 7) readonly buffer QsPoolBuf { uint qsPool[]; };
uniform uvec2 qsStepBits; // the double: metres per integer step of Grid-mode heightfields
uniform uint qsBlock;   // block side, values
// Division by the block side: a shift when it is a power of two (QS_BLOCK_SHIFT), since
// llvmpipe divides vectors lane by lane.
uint blocksOf(uint v) {
#ifdef QS_BLOCK_SHIFT
    return v >> QS_BLOCK_SHIFT;
#else
    return v / qsBlock;
#endif
}
const uint STAR = 0xffffu;

// The bits of v (< 2^16) moved to the even positions.
uint spreadBits(uint v) {
    v = (v | (v << 8)) & 0x00ff00ffu;
    v = (v | (v << 4)) & 0x0f0f0f0fu;
    v = (v | (v << 2)) & 0x33333333u;
    return (v | (v << 1)) & 0x55555555u;
}

// Rank of (x, y) in the Morton order of the valid cells of an nx x ny grid (of the values
// inside a block: at most 64 x 64).
uint mortonRank(uint nx, uint ny, uint x, uint y) {
    uint side = max(nx, ny);
    int level = side > 1u ? findMSB(side - 1u) + 1 : 0;
    uint rank = 0u, ox = 0u, oy = 0u;
    while (level-- > 0) {
        uint s = 1u << uint(level);
        if (nx - ox >= 2u * s && ny - oy >= 2u * s)
            return rank + (spreadBits(x & (2u * s - 1u)) | (spreadBits(y & (2u * s - 1u)) << 1));
        uint wl = min(s, nx - ox), hb = min(s, ny - oy);
        uint wr = nx > ox + s ? min(s, nx - ox - s) : 0u;
        bool right = ((x >> uint(level)) & 1u) != 0u, top = ((y >> uint(level)) & 1u) != 0u;
        if (top) {
            rank += (wl + wr) * hb;
            oy += s;
        }
        if (right) {
            rank += wl * (top ? min(s, ny - oy) : hb);
            ox += s;
        }
    }
    return rank;
}

// Delta number `rank` of `width` bits (1..32) packed LSB-first from word `data`.
uint readDelta(uint data, uint rank, uint width) {
    uint bit = rank * width; // < 2^32: a block has at most 4096 values of 32 bits
    uint word = data + (bit >> 5), shift = bit & 31u;
    uint v = qsPool[word] >> shift;
    if (shift + width > 32u) v |= qsPool[word + 1u] << (32u - shift);
    return width == 32u ? v : v & ((1u << width) - 1u);
}

// Height of entry e at cell (i, j), metres above z_base: the integer n of its heightfield
// (64 bits: the heightfield's minimum + the block's base + the delta, wrapping) as a height.
float qsHeight(uint e, uint i, uint j) {
    uvec4 f = qsField[qsEntry[e].y];
    uint h0 = f.x, x = i - f.y, y = j - f.z, b = qsBlock;
    uint w = qsPool[h0], hgt = qsPool[h0 + 1u];
    uint bx = blocksOf(x), by = blocksOf(y);
    uint nbx = blocksOf(w - 1u) + 1u, nby = blocksOf(hgt - 1u) + 1u;
    uint desc = h0 + 5u + 2u * (bx + nbx * by); // descriptors uploaded in row-major order
    uint bits = qsPool[desc + 1u] >> 26;
    uint carry;
    uint lo = uaddCarry(qsPool[h0 + 3u], qsPool[desc], carry);
    uint hi = qsPool[h0 + 4u] + carry;
    if (bits != 0u) {
        uint data = h0 + 5u + 2u * nbx * nby + (qsPool[desc + 1u] & 0x3ffffffu);
        uint bw = min(b, w - bx * b), bh = min(b, hgt - by * b);
        lo = uaddCarry(lo, readDelta(data, mortonRank(bw, bh, x - bx * b, y - by * b), bits), carry);
        hi += carry;
    }
    if ((qsPool[h0 + 2u] & 0xffu) == 0u) { // Grid mode: n (signed) steps of the grid
        double n = (hi & 0x80000000u) != 0u
                       ? -(double(~hi) * 4294967296.0LF + double(~lo) + 1.0LF)
                       : double(hi) * 4294967296.0LF + double(lo);
        return float(n * packDouble2x32(qsStepBits));
    }
    return uintBitsToFloat((lo & 0x80000000u) != 0u ? (lo & 0x7fffffffu) : ~lo); // float bits
}

// The leaf the ray is in: its effective gstack (no *-intervals) is every column's stack.
uint leafFirst = 0u, leafCount = 0u;

struct Stack { uint first; uint n; uint i; uint j; };

Stack stackOf(uint i, uint j) { return Stack(leafFirst, leafCount, i, j); }
float topOf(Stack s, uint k) { return qsHeight(qsEff[s.first + k], s.i, s.j) * zScale; }
uint materialOf(Stack s, uint k) { return qsEntry[qsEff[s.first + k]].x; }
)";

// The exact traversal of one column and the 2-D DDA over a rectangle of cells; the stepped
// traversal (stacks only).
const char* kTraversal = R"(
// First interval whose top is at or above z (n if none).
uint lowerBound(Stack s, float z) {
    uint lo = 0u, hi = s.n;
    while (lo < hi) {
        uint mid = (lo + hi) >> 1;
        if (topOf(s, mid) < z) lo = mid + 1u; else hi = mid;
    }
    return lo;
}

#ifndef STRATA_STEPPED
void column(uint i, uint j, vec3 o, vec3 d, float t, float tEnd, float realPerT) {
    uint c = i + uint(gridSize.x) * j;
    float za = o.z + d.z * t, zb = o.z + d.z * tEnd;
    if (min(za, zb) >= cellTopOf(c)) return;
    float factor = cellFactor(c);
    if (factor == 0.0) return;
    Stack s = stackOf(i, j);
    uint k = lowerBound(s, za);
    if (d.z < 0.0) {
        bool topFace = k == s.n || (k + 1u == s.n && za >= topOf(s, k) - 1e-5 * boxHi.z);
        if (k == s.n) {
            k = s.n - 1u;
            t = max(t, (topOf(s, k) - o.z) / d.z);
        }
        for (;;) {
            if (t >= tEnd) return;
            float below = k > 0u ? topOf(s, k - 1u) : 0.0;
            float tb = min(tEnd, (below - o.z) / d.z);
            addSegment(materialOf(s, k), factor, t, tb, realPerT, topFace, o, d);
            topFace = false;
            if (accAlpha >= OPAQUE_ALPHA || k == 0u) return;
            t = tb;
            --k;
        }
    } else if (d.z > 0.0) {
        for (; k < s.n && t < tEnd; ++k) {
            float tb = min(tEnd, (topOf(s, k) - o.z) / d.z);
            addSegment(materialOf(s, k), factor, t, tb, realPerT, false, o, d);
            if (accAlpha >= OPAQUE_ALPHA) return;
            t = tb;
        }
    } else if (k < s.n && za > 0.0) {
        addSegment(materialOf(s, k), factor, t, tEnd, realPerT, false, o, d);
    }
}

// The cells of rectangle r (first column, first row, columns, rows) crossed over [t0, t1],
// which lies over r.
void cells(uvec4 r, vec3 o, vec3 d, float t0, float t1, float realPerT) {
    vec3 p = o + d * t0;
    int i = int(clamp(floor(p.x / cellSize.x), float(r.x), float(r.x + r.z - 1u)));
    int j = int(clamp(floor(p.y / cellSize.y), float(r.y), float(r.y + r.w - 1u)));
    int si = d.x > 0.0 ? 1 : -1, sj = d.y > 0.0 ? 1 : -1;
    float tdx = d.x != 0.0 ? cellSize.x / abs(d.x) : INF;
    float tdy = d.y != 0.0 ? cellSize.y / abs(d.y) : INF;
    float tmx = d.x != 0.0 ? (float(i + (d.x > 0.0 ? 1 : 0)) * cellSize.x - o.x) / d.x : INF;
    float tmy = d.y != 0.0 ? (float(j + (d.y > 0.0 ? 1 : 0)) * cellSize.y - o.y) / d.y : INF;
    float t = t0;
    for (;;) {
        float te = min(min(tmx, tmy), t1);
        column(uint(i), uint(j), o, d, t, te, realPerT);
        if (accAlpha >= OPAQUE_ALPHA || te >= t1) return;
        t = te;
        if (tmx <= tmy) {
            i += si;
            tmx += tdx;
            if (i < int(r.x) || i >= int(r.x + r.z)) return;
        } else {
            j += sj;
            tmy += tdy;
            if (j < int(r.y) || j >= int(r.y + r.w)) return;
        }
    }
}

#ifndef STRATA_QUADSTACK
void traverse(vec3 o, vec3 d, float t0, float t1, float realPerT) {
    cells(uvec4(0u, 0u, uvec2(gridSize)), o, d, t0, t1, realPerT);
}
#endif
#else
void traverse(vec3 o, vec3 d, float t0, float t1, float realPerT) {
    float h = stepLength;
    for (float t = t0 + 0.5 * h; t < t1; t += h) {
        vec3 p = o + d * t;
        uint i = uint(clamp(floor(p.x / cellSize.x), 0.0, float(gridSize.x - 1)));
        uint j = uint(clamp(floor(p.y / cellSize.y), 0.0, float(gridSize.y - 1)));
        uint c = i + uint(gridSize.x) * j;
        if (p.z > cellTopOf(c) || p.z <= 0.0) continue;
        float factor = cellFactor(c);
        if (factor == 0.0) continue;
        Stack s = stackOf(i, j);
        uint k = lowerBound(s, p.z);
        if (k == s.n) continue;
        bool topFace = k + 1u == s.n && d.z < 0.0 && p.z > topOf(s, k) + h * d.z;
        addSegment(materialOf(s, k), factor, t - 0.5 * h, t + 0.5 * h, realPerT, topFace, o, d);
        if (accAlpha >= OPAQUE_ALPHA) return;
    }
}
#endif
)";

// The quadtree level of the QuadStack traversal (CpuTraversal.cpp's QuadStackTracer without
// recursion, which GLSL lacks): down to the node that holds the ray's next piece, which is
// skipped when it lies above the node's highest top, or in a leaf composited at once when it
// stays inside one interval of the leaf's effective gstack, else crossed cell by cell; then back
// up the path to the deepest node the ray has not left, and down again. Pieces end where the
// ray crosses a node's split lines, so every step moves forward.
const char* kQuadTraversal = R"(
// The child of rectangle r holding cell (i, j), and a child's rectangle (CellRect's rule).
uint childAt(uvec4 r, uint i, uint j) {
    bool east = i >= r.x + (r.z + 1u) / 2u, north = j >= r.y + (r.w + 1u) / 2u;
    if (r.z > 1u && r.w > 1u) return uint(east) + 2u * uint(north);
    return uint(r.z > 1u ? east : north);
}
uvec4 childRect(uvec4 r, uint c) {
    uint wl = (r.z + 1u) / 2u, hl = (r.w + 1u) / 2u;
    bool east = r.z > 1u && (r.w > 1u ? (c & 1u) != 0u : c == 1u);
    bool north = r.w > 1u && (r.z > 1u ? (c & 2u) != 0u : c == 1u);
    return uvec4(east ? r.x + wl : r.x, north ? r.y + hl : r.y,
                 r.z > 1u ? (east ? r.z - wl : wl) : r.z, r.w > 1u ? (north ? r.w - hl : hl) : r.w);
}

#if !defined(STRATA_DRAPE) && !defined(STRATA_BOREHOLES)
// [a, b], at heights zlo .. zhi, inside one interval of node nd's effective gstack over the
// whole node: composited at once. False when it is not, or when the interval is a *.
bool wholeInterval(uvec4 nd, float zlo, float zhi, float a, float b, float realPerT, vec3 o,
                   vec3 d) {
    float below = 0.0; // highest bottom of the entry, over its node
    for (uint k = 0u; k < nd.z; ++k) {
        uvec4 en = qsEntry[qsEff[nd.y + k]];
        if (zlo > below * zScale && zhi <= uintBitsToFloat(en.z) * zScale) {
            if (en.x == STAR) return false; // the children tell
            addSegment(en.x, 1.0, a, b, realPerT, false, o, d);
            return true;
        }
        below = max(below, uintBitsToFloat(en.w));
        if (below * zScale >= zhi) return false;
    }
    return false;
}
#endif

// The path from the root to the node of the ray's current piece: per level the node, its
// rectangle and where the ray's piece over it ends. A w x h rectangle reaches one cell in
// at most ceil(log2(max(w, h))) splits, so 34 levels hold any 32-bit grid.
const int MAX_DEPTH = 34;
uint pathNode[MAX_DEPTH];
uvec4 pathRect[MAX_DEPTH];
float pathEnd[MAX_DEPTH];

void traverse(vec3 o, vec3 d, float t0, float t1, float realPerT) {
    int level = 0;
    pathNode[0] = 0u;
    pathRect[0] = uvec4(0u, 0u, uvec2(gridSize));
    pathEnd[0] = t1;
    float t = t0;
    bool entered = true; // the node at `level` is met for the first time, over [t, pathEnd]
    for (;;) {
        uint n = pathNode[level];
        uvec4 r = pathRect[level];
        float e = pathEnd[level];
        uvec4 nd = qsNode[n];
        bool done = false; // the piece [t, e] is finished at this node
        if (entered) {
            float za = o.z + d.z * t, zb = o.z + d.z * e;
            float zlo = min(za, zb), zhi = max(za, zb);
            done = zlo >= uintBitsToFloat(nd.w) * zScale; // empty space above the node
#if !defined(STRATA_DRAPE) && !defined(STRATA_BOREHOLES)
            // Only at leaves: on llvmpipe the test at every internal node on the way down
            // cost more than it saved (ray pass 1.3-1.6x slower on A, B and the sample).
            if (!done && nd.x == 0u) done = wholeInterval(nd, zlo, zhi, t, e, realPerT, o, d);
#endif
            if (!done && nd.x == 0u) {
                leafFirst = nd.y;
                leafCount = nd.z;
                cells(r, o, d, t, e, realPerT);
                done = true;
            }
        }
        if (done) {
            if (accAlpha >= OPAQUE_ALPHA) return;
            t = e;
            // Up to the deepest ancestor whose piece goes on beyond t.
            while (level >= 0 && pathEnd[level] <= t) --level;
            if (level < 0) return;
            entered = false;
            continue;
        }
        // The next piece of [t, e] in one child: up to the first split line crossed after t.
        uint wl = (r.z + 1u) / 2u, hl = (r.w + 1u) / 2u;
        float pe = e;
        if (r.z > 1u && d.x != 0.0) {
            float c = (float(r.x + wl) * cellSize.x - o.x) / d.x;
            if (c > t && c < pe) pe = c;
        }
        if (r.w > 1u && d.y != 0.0) {
            float c = (float(r.y + hl) * cellSize.y - o.y) / d.y;
            if (c > t && c < pe) pe = c;
        }
        vec3 p = o + d * (0.5 * (t + pe));
        uint i = uint(clamp(floor(p.x / cellSize.x), float(r.x), float(r.x + r.z - 1u)));
        uint j = uint(clamp(floor(p.y / cellSize.y), float(r.y), float(r.y + r.w - 1u)));
        uint c = childAt(r, i, j);
        ++level;
        pathNode[level] = nd.x + c;
        pathRect[level] = childRect(r, c);
        pathEnd[level] = pe;
        entered = true;
    }
}
)";

const char* kRayMain = R"(
void main() {
    vec3 d = rayDir(imagePixel());
#ifdef STRATA_VECTORS
    vec4 v = texelFetch(vectorTex, ivec2(gl_FragCoord.xy), 0);
    vecT = v.x;
    vecRgb = v.yzw;
#endif
    float t0, t1;
    bool hit = clipRay(eye, d, t0, t1);
#ifdef STRATA_CUTAWAY
    if (hit) {
        vec3 ad = abs(d);
        float te = INF;
        if (ad.x > 0.0) te = min(te, cutawayHalf.x / ad.x);
        if (ad.y > 0.0) te = min(te, cutawayHalf.y / ad.y);
        if (ad.z > 0.0) te = min(te, cutawayHalf.z / ad.z);
        t0 = max(t0, te);
        hit = t0 < t1;
    }
#endif
    if (hit) {
        float realPerT = length(vec3(d.xy, d.z / zScale));
        traverse(eye, d, t0, t1, realPerT);
    }
    hitVector();
    outColour = vec4(accRgb, accAlpha);
    outDepth = accDepth;
}
)";

const char* kComposePass = R"(
uniform sampler2D colourTex;
uniform sampler2D depthTex;
uniform vec3 background;
uniform int transparentBackground;
#ifdef STRATA_SHADING
uniform float ambient;
uniform float diffuse;
uniform vec3 lightDir;
#endif
layout(location = 0) out vec4 outColour;

// Texel of image pixel (x, y), row 0 at the top.
ivec2 texel(ivec2 p) { return ivec2(p.x, int(viewport.y) - 1 - p.y); }

#ifdef STRATA_SHADING
vec3 positionAt(ivec2 p, float t) { return eye + rayDir(vec2(p) + 0.5) * t; }

// The neighbour at offset k along axis `axis` ((1,0) or (0,1)), weighted by its offset, if it
// lies on the same surface as the centre.
void gradientTap(ivec2 p, ivec2 axis, int k, float tc, vec3 pc, float limit, inout vec3 g) {
    ivec2 q = p + axis * k;
    if (q.x < 0 || q.y < 0 || q.x >= int(viewport.x) || q.y >= int(viewport.y)) return;
    float tn = texelFetch(depthTex, texel(q), 0).r;
    if (isinf(tn) || abs(tn - tc) > limit * float(abs(k))) return;
    g += float(k) * (positionAt(q, tn) - pc);
}

vec3 normalAt(ivec2 p, float tc) {
    float limit = 12.0 * 2.0 * tanHalf.y * tc / viewport.y;
    vec3 pc = positionAt(p, tc);
    vec3 gx = vec3(0.0), gy = vec3(0.0);
#ifdef STRATA_SMOOTH_NORMALS
    // Every pixel of the window, each weighted by its offset along both axes.
    for (int oy = -KERNEL_RADIUS; oy <= KERNEL_RADIUS; ++oy)
        for (int ox = -KERNEL_RADIUS; ox <= KERNEL_RADIUS; ++ox) {
            ivec2 q = p + ivec2(ox, oy);
            if ((ox == 0 && oy == 0) || q.x < 0 || q.y < 0 || q.x >= int(viewport.x) ||
                q.y >= int(viewport.y))
                continue;
            float tn = texelFetch(depthTex, texel(q), 0).r;
            if (isinf(tn) || abs(tn - tc) > limit * float(max(abs(ox), abs(oy)))) continue;
            vec3 v = positionAt(q, tn) - pc;
            gx += float(ox) * v;
            gy += float(oy) * v;
        }
#else
    for (int k = 1; k <= KERNEL_RADIUS; ++k) { // a define: llvmpipe unrolls the taps
        gradientTap(p, ivec2(1, 0), k, tc, pc, limit, gx);
        gradientTap(p, ivec2(1, 0), -k, tc, pc, limit, gx);
        gradientTap(p, ivec2(0, 1), k, tc, pc, limit, gy);
        gradientTap(p, ivec2(0, 1), -k, tc, pc, limit, gy);
    }
#endif
    vec3 dir = rayDir(vec2(p) + 0.5);
    vec3 n = cross(gy, gx);
    float len = length(n);
    if (!(len > 1e-12 * max(1.0, tc * tc))) return -dir;
    n /= len;
    return dot(n, dir) > 0.0 ? -n : n;
}
#endif

void main() {
    ivec2 p = ivec2(int(gl_FragCoord.x), int(viewport.y) - 1 - int(gl_FragCoord.y));
    vec4 c = texelFetch(colourTex, texel(p), 0);
    vec3 rgb = c.rgb;
#ifdef STRATA_SHADING
    float t = texelFetch(depthTex, texel(p), 0).r;
    if (!isinf(t)) {
        vec3 n = normalAt(p, t);
        rgb *= ambient + diffuse * max(0.0, dot(n, lightDir));
    }
#endif
    float alpha = 1.0;
    if (transparentBackground != 0) {
        alpha = c.a;
        rgb = c.a > 0.0 ? rgb / c.a : vec3(0.0);
    } else {
        rgb += (1.0 - c.a) * background;
    }
    outColour = vec4(clamp(rgb, 0.0, 1.0), alpha);
}
)";

// tileWord(tile, index): one switch over the tile buffers the variant declares.
std::string tileAccess(unsigned tileCount) {
    std::string s;
    for (unsigned t = 0; t < tileCount; ++t)
        s += "layout(std430, binding = " + std::to_string(3 + t) +
             ") readonly buffer Tile" + std::to_string(t) + " { uint tile" + std::to_string(t) +
             "[]; };\n";
    s += "uint tileWord(uint tile, uint idx) {\n";
    if (tileCount == 1) {
        s += "    return tile0[idx];\n";
    } else {
        s += "    switch (tile) {\n";
        for (unsigned t = 0; t + 1 < tileCount; ++t)
            s += "    case " + std::to_string(t) + "u: return tile" + std::to_string(t) + "[idx];\n";
        s += "    default: return tile" + std::to_string(tileCount - 1) + "[idx];\n    }\n";
    }
    s += "}\n";
    return s;
}
} // namespace

std::string fullScreenVertexShader() {
    return R"(#version 450 core
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
)";
}

std::string rayPassShader(const std::vector<std::string>& defines, unsigned tileCount) {
    return header(defines) + "#define TILE_COUNT " + std::to_string(tileCount) + "\n" + kCamera +
           tileAccess(tileCount) + kRayCommon + kGridStacks + kTraversal + kRayMain;
}

std::vector<std::string> quadStackDefines(std::vector<std::string> defines) {
    defines.push_back("STRATA_QUADSTACK");
    std::sort(defines.begin(), defines.end());
    return defines;
}

std::string quadStackRayPassShader(std::vector<std::string> defines, unsigned blockSize) {
    defines = quadStackDefines(std::move(defines));
    std::string block;
    if (std::has_single_bit(blockSize))
        block = "#define QS_BLOCK_SHIFT " + std::to_string(std::countr_zero(blockSize)) + "u\n";
    return header(defines) + block + kCamera + kRayCommon + kQuadStack + kTraversal + kQuadTraversal +
           kRayMain;
}

std::string composePassShader(const std::vector<std::string>& defines, unsigned kernelRadius) {
    return header(defines) + "#define KERNEL_RADIUS " + std::to_string(kernelRadius) + "\n" +
           kCamera + kComposePass;
}

} // namespace strata::render::detail
