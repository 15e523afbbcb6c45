// The OSMesa context, the model's storage buffers, the shader variants and the two passes.

#include "strata/render/GlRenderer.hpp"

#include "GlShaders.hpp"
#include "strata/core/StackUpload.hpp"
#include "strata/quadstack/QuadStackUpload.hpp"
#include "strata/util/Error.hpp"

// Prototypes of GL 4.x from glext.h, which osmesa.h pulls in through gl.h; libOSMesa exports
// every GL entry point, so no loader is needed.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <span>
#include <string_view>
#include <thread>

namespace strata::render {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

void checkGl(const char* what) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    const char* name = e == GL_OUT_OF_MEMORY       ? "out of memory"
                       : e == GL_INVALID_VALUE     ? "invalid value"
                       : e == GL_INVALID_OPERATION ? "invalid operation"
                       : e == GL_INVALID_ENUM      ? "invalid enum"
                                                   : "error";
    throw UnsupportedError(std::string("render (OpenGL): ") + what + " failed: " + name +
                           " (GL error 0x" + [&] {
                               char buf[16];
                               std::snprintf(buf, sizeof buf, "%04x", unsigned(e));
                               return std::string(buf);
                           }() + ")");
}

// The info log of a shader or program whose compile or link failed (`getiv` and `getLog`
// are the glGetShader* or glGetProgram* pair).
template <class GetIv, class GetLog>
std::string infoLog(GLuint object, GetIv getiv, GetLog getLog) {
    GLint len = 0;
    getiv(object, GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    getLog(object, len, nullptr, log.data());
    return log.c_str();
}

GLuint compile(GLenum type, const std::string& src, const char* what) {
    const GLuint sh = glCreateShader(type);
    const char* p = src.c_str();
    glShaderSource(sh, 1, &p, nullptr);
    glCompileShader(sh);
    GLint ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = infoLog(sh, glGetShaderiv, glGetShaderInfoLog);
        glDeleteShader(sh);
        throw UnsupportedError(std::string("render (OpenGL): the ") + what +
                               " shader does not compile: " + log);
    }
    return sh;
}

GLuint link(const std::string& vs, const std::string& fs, const char* what) {
    const GLuint v = compile(GL_VERTEX_SHADER, vs, "vertex");
    const GLuint f = compile(GL_FRAGMENT_SHADER, fs, what);
    const GLuint prog = glCreateProgram();
    glAttachShader(prog, v);
    glAttachShader(prog, f);
    glLinkProgram(prog);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        const std::string log = infoLog(prog, glGetProgramiv, glGetProgramInfoLog);
        glDeleteProgram(prog);
        throw UnsupportedError(std::string("render (OpenGL): the ") + what +
                               " program does not link: " + log);
    }
    return prog;
}

// The hash of an array's bytes.
template <class Span> std::size_t bytes(const Span& span) {
    return std::hash<std::string_view>{}(std::string_view(
        reinterpret_cast<const char*>(span.data()), span.size() * sizeof(span[0])));
}

// What identifies a model's content: a hash of its arrays and grid (a few ms for ten million
// intervals, much less than an upload), so a new model at a reused address is uploaded anew.
std::size_t fingerprint(const StackGrid& g) {
    std::size_t h = bytes(g.tops());
    h = h * 1000003u ^ bytes(g.materialIds());
    h = h * 1000003u ^ bytes(g.cellFlags());
    const auto& o = g.offsets();
    h = h * 1000003u ^ (o.width() == OffsetWidth::Narrow32 ? bytes(o.narrow()) : bytes(o.wide()));
    const auto& gr = g.grid();
    for (double v : {gr.x0, gr.y0, gr.dx, gr.dy, double(gr.nx), double(gr.ny), g.zBase()})
        h = h * 1000003u ^ std::hash<double>{}(v);
    return h;
}

// The same for a QuadStack: its tree, entries, heightfield words, flags and grid.
std::size_t fingerprint(const quadstack::QuadStack& qs) {
    std::size_t h = 0x51u; // a QuadStack and a grid of equal bytes are different models
    h = h * 1000003u ^ bytes(qs.nodes());
    h = h * 1000003u ^ bytes(qs.entryMaterials());
    h = h * 1000003u ^ bytes(qs.entryHeightfields());
    h = h * 1000003u ^ bytes(qs.heightfieldOwners());
    h = h * 1000003u ^ bytes(qs.heightfields().words());
    h = h * 1000003u ^ bytes(qs.heightfields().index());
    h = h * 1000003u ^ bytes(qs.cellFlags());
    const auto& gr = qs.grid();
    for (double v : {gr.x0, gr.y0, gr.dx, gr.dy, double(gr.nx), double(gr.ny), qs.zBase(),
                     qs.heightfields().step(), double(qs.heightfields().blockSize())})
        h = h * 1000003u ^ std::hash<double>{}(v);
    return h;
}

GLint loc(GLuint prog, const char* name) { return glGetUniformLocation(prog, name); }

void setCamera(GLuint prog, const Scene& s) {
    const auto& c = s.camera;
    glUniform3f(loc(prog, "eye"), float(c.eye.x), float(c.eye.y), float(c.eye.z));
    glUniform3f(loc(prog, "camForward"), float(c.forward.x), float(c.forward.y), float(c.forward.z));
    glUniform3f(loc(prog, "camRight"), float(c.right.x), float(c.right.y), float(c.right.z));
    glUniform3f(loc(prog, "camUp"), float(c.up.x), float(c.up.y), float(c.up.z));
    glUniform2f(loc(prog, "tanHalf"), float(c.tanHalfFovX()), float(c.tanHalfFovY));
    glUniform2f(loc(prog, "viewport"), float(c.width), float(c.height));
}
} // namespace

struct GlRenderer::Impl {
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> osmesaBuffer; // 1x1: every pass draws into framebuffer objects
    std::uint64_t maxBlock = 0;
    std::uint64_t tileCap = 0;
    GLuint vao = 0;
    // The model.
    bool hasModel = false;
    std::size_t modelFingerprint = 0;
    StackUpload upload;
    GLuint cellTopBuf = 0, shadeBuf = 0, flagBuf = 0;
    std::vector<GLuint> tileBufs;
    std::vector<GLuint> tileMatBase, tileTopBase, tileFirstRow;
    std::vector<GLuint> qsBufs; // a QuadStack: nodes, effective gstacks, entries, fields, pool
    double qsStep = 0.0;
    GLuint qsBlock = 8;
    std::map<std::string, std::uint64_t> bufferBytes;
    // Shader variants by their source.
    std::map<std::string, GLuint> programs;
    // Framebuffers of the current size.
    std::uint32_t fbWidth = 0, fbHeight = 0;
    GLuint rayFbo = 0, colourTex = 0, depthTex = 0, outFbo = 0, outTex = 0;
    // The draped image of the last scene that had one.
    GLuint drapeTex = 0;
    std::shared_ptr<const SceneDrape> drapeOf; // held, so its address names it
    std::uint64_t drapeBytes = 0;
    // The vector layers rasterised for the last scene that had them.
    GLuint vectorTex = 0;
    std::shared_ptr<const VectorOverlay> vectorsOf;
    GlFrameStats stats;

    ~Impl() {
        if (!ctx) return;
        releaseModel();
        releaseFramebuffers();
        if (drapeTex) glDeleteTextures(1, &drapeTex);
        if (vectorTex) glDeleteTextures(1, &vectorTex);
        for (auto& [src, p] : programs) glDeleteProgram(p);
        if (vao) glDeleteVertexArrays(1, &vao);
        OSMesaDestroyContext(ctx);
    }

    void releaseModel() {
        for (GLuint* b : {&cellTopBuf, &shadeBuf, &flagBuf})
            if (*b) glDeleteBuffers(1, b), *b = 0;
        if (!tileBufs.empty()) glDeleteBuffers(GLsizei(tileBufs.size()), tileBufs.data());
        tileBufs.clear();
        if (!qsBufs.empty()) glDeleteBuffers(GLsizei(qsBufs.size()), qsBufs.data());
        qsBufs.clear();
        bufferBytes.clear();
        hasModel = false;
    }

    void releaseFramebuffers() {
        for (GLuint* f : {&rayFbo, &outFbo})
            if (*f) glDeleteFramebuffers(1, f), *f = 0;
        for (GLuint* t : {&colourTex, &depthTex, &outTex})
            if (*t) glDeleteTextures(1, t), *t = 0;
        fbWidth = fbHeight = 0;
    }

    GLuint makeBuffer(const char* name, const void* data, std::uint64_t bytes) {
        GLuint b = 0;
        glGenBuffers(1, &b);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, b);
        // A zero-sized store cannot be bound; a word of padding costs nothing.
        const std::uint32_t zero = 0;
        glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(std::max<std::uint64_t>(bytes, 4)),
                     bytes ? data : &zero, GL_STATIC_DRAW);
        checkGl(name);
        bufferBytes[name] += std::max<std::uint64_t>(bytes, 4);
        return b;
    }

    void makeCurrent();
    /// The ray pass of `ray` (its model's buffers and uniforms set), the compose pass and
    /// the read-back; the frame's statistics completed into `st`.
    RenderedImage frame(const Scene& scene, GLuint ray, GlFrameStats& st);

    void uploadModel(const StackGrid& g, std::size_t fp) {
        releaseModel();
        // Each tile holds offsets (4 bytes per cell), materials (2 per interval) and tops (4).
        const std::uint64_t words = maxBlock / 4;
        const std::uint64_t cellWords = g.cellCount() + 1;
        if (words <= cellWords + 16)
            throw UnsupportedError("render (OpenGL): the model's " +
                                   std::to_string(g.cellCount()) +
                                   " cells do not fit one storage buffer of " +
                                   std::to_string(maxBlock) + " bytes; use --cpu");
        std::uint64_t perTile = std::min<std::uint64_t>(
            UINT32_MAX, (words - cellWords - 2) * 2 / 3);
        if (tileCap) perTile = std::min(perTile, tileCap);
        upload = makeStackUpload(g, perTile);
        if (upload.tiles.size() > 13)
            throw UnsupportedError("render (OpenGL): the model needs " +
                                   std::to_string(upload.tiles.size()) +
                                   " storage buffers of at most " + std::to_string(maxBlock) +
                                   " bytes, more than a fragment shader binds (13); use --cpu");
        cellTopBuf = makeBuffer("cell_top", upload.cellTop.data(), upload.cellTop.size() * 4);
        tileMatBase.clear();
        tileTopBase.clear();
        tileFirstRow.clear();
        for (const auto& t : upload.tiles) {
            std::vector<std::uint32_t> data;
            data.reserve(t.offsets.size() + t.materialWords.size() + t.tops.size());
            data.insert(data.end(), t.offsets.begin(), t.offsets.end());
            tileMatBase.push_back(GLuint(data.size()));
            data.insert(data.end(), t.materialWords.begin(), t.materialWords.end());
            tileTopBase.push_back(GLuint(data.size()));
            const std::size_t at = data.size();
            data.resize(at + t.tops.size());
            if (!t.tops.empty()) std::memcpy(data.data() + at, t.tops.data(), t.tops.size() * 4);
            tileFirstRow.push_back(t.firstRow);
            tileBufs.push_back(makeBuffer("tiles", data.data(), data.size() * 4));
        }
        hasModel = true;
        modelFingerprint = fp;
    }

    void uploadQuadStack(const quadstack::QuadStack& qs, const quadstack::RayBounds& bounds,
                         std::size_t fp) {
        releaseModel();
        const auto up = quadstack::makeQuadStackUpload(qs, bounds);
        const auto add = [&](const char* name, std::span<const std::uint32_t> words) {
            if (4 * std::uint64_t(words.size()) > maxBlock)
                throw UnsupportedError(std::string("render (OpenGL): the QuadStack's ") + name +
                                       " (" + std::to_string(4 * words.size()) +
                                       " bytes) exceed the largest storage buffer (" +
                                       std::to_string(maxBlock) + " bytes); use --cpu");
            qsBufs.push_back(makeBuffer(name, words.data(), 4 * std::uint64_t(words.size())));
        };
        cellTopBuf = makeBuffer("cell_top", bounds.cellTop.data(), 4 * bounds.cellTop.size());
        add("quadtree", up.nodes); // bindings 3 .. 7 in this order
        add("effective_gstacks", up.effective);
        add("gstack_entries", up.entries);
        add("heightfield_index", up.fields);
        add("heightfields", up.pool);
        qsStep = up.step;
        qsBlock = up.blockSize;
        hasModel = true;
        modelFingerprint = fp;
    }

    void uploadFlags(std::span<const std::uint8_t> flags, std::uint64_t cells) {
        std::vector<std::uint32_t> words((cells + 3) / 4, 0u);
        for (std::size_t c = 0; c < flags.size(); ++c)
            words[c >> 2] |= std::uint32_t(flags[c]) << ((c & 3u) * 8u);
        flagBuf = makeBuffer("cell_flags", words.data(), words.size() * 4);
    }

    void uploadShades(const Scene& s) {
        std::vector<float> v(4 * s.shades.size());
        for (std::size_t m = 0; m < s.shades.size(); ++m) {
            const auto& sh = s.shades[m];
            v[4 * m + 0] = float(sh.rgb.r);
            v[4 * m + 1] = float(sh.rgb.g);
            v[4 * m + 2] = float(sh.rgb.b);
            v[4 * m + 3] = std::isinf(sh.sigma) ? -1.0f : float(sh.sigma);
        }
        if (shadeBuf) {
            glDeleteBuffers(1, &shadeBuf);
            bufferBytes.erase("material_shades");
        }
        shadeBuf = makeBuffer("material_shades", v.data(), v.size() * 4);
    }

    GLuint texture(GLenum internal, std::uint32_t w, std::uint32_t h) {
        GLuint t = 0;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexStorage2D(GL_TEXTURE_2D, 1, internal, GLsizei(w), GLsizei(h));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        checkGl("texture allocation");
        return t;
    }

    void ensureFramebuffers(std::uint32_t w, std::uint32_t h) {
        if (w == fbWidth && h == fbHeight) return;
        releaseFramebuffers();
        colourTex = texture(GL_RGBA32F, w, h);
        depthTex = texture(GL_R32F, w, h);
        outTex = texture(GL_RGBA8, w, h);
        glGenFramebuffers(1, &rayFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, rayFbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colourTex, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, depthTex, 0);
        const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glDrawBuffers(2, both);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw UnsupportedError("render (OpenGL): the ray-pass framebuffer is incomplete");
        glGenFramebuffers(1, &outFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, outFbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, outTex, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw UnsupportedError("render (OpenGL): the output framebuffer is incomplete");
        checkGl("framebuffers");
        fbWidth = w;
        fbHeight = h;
    }

    void uploadDrape(const std::shared_ptr<const SceneDrape>& held) {
        if (drapeOf == held && drapeTex) return;
        const auto& d = *held;
        if (drapeTex) glDeleteTextures(1, &drapeTex);
        glGenTextures(1, &drapeTex);
        glBindTexture(GL_TEXTURE_2D, drapeTex);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, GLsizei(d.grid.nx), GLsizei(d.grid.ny));
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, GLsizei(d.grid.nx), GLsizei(d.grid.ny), GL_RGBA,
                        GL_UNSIGNED_BYTE, d.rgba.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        checkGl("drape texture (largest side 16384 pixels)");
        drapeOf = held;
        drapeBytes = d.rgba.size();
    }

    void uploadVectors(const std::shared_ptr<const VectorOverlay>& held) {
        if (vectorsOf == held && vectorTex) return;
        if (vectorTex) glDeleteTextures(1, &vectorTex);
        const auto& v = *held;
        // GL's row 0 is the bottom row of the image.
        std::vector<float> flipped(v.rgba.size());
        const std::size_t row = 4 * std::size_t(v.width);
        for (std::uint32_t y = 0; y < v.height; ++y)
            std::memcpy(&flipped[row * y], &v.rgba[row * (v.height - 1 - y)], row * sizeof(float));
        vectorTex = texture(GL_RGBA32F, v.width, v.height);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, GLsizei(v.width), GLsizei(v.height), GL_RGBA,
                        GL_FLOAT, flipped.data());
        checkGl("vector layer texture");
        vectorsOf = held;
    }

    GLuint program(const std::string& fs, const char* what, double& compileMs) {
        auto it = programs.find(fs);
        if (it != programs.end()) return it->second;
        const auto t = Clock::now();
        const GLuint p = link(detail::fullScreenVertexShader(), fs, what);
        compileMs += msSince(t);
        programs.emplace(fs, p);
        return p;
    }
};

GlRenderer::GlRenderer(unsigned threads) : m_impl(std::make_unique<Impl>()) {
    if (!std::getenv("LP_NUM_THREADS")) {
        const unsigned n = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
        setenv("LP_NUM_THREADS", std::to_string(n).c_str(), 0);
    }
    OSMesaContext ctx = nullptr;
    // Highest first; 4.3 is the least with shader storage buffers.
    for (int minor : {6, 5, 4, 3}) {
        const int attrs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                             OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                             OSMESA_CONTEXT_MAJOR_VERSION, 4,
                             OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
        ctx = OSMesaCreateContextAttribs(attrs, nullptr);
        if (ctx) break;
    }
    if (!ctx) {
        // Say what there is: a compatibility context reports the version Mesa can do.
        std::string found = "none";
        const int attrs[] = {OSMESA_FORMAT, OSMESA_RGBA, 0};
        if (OSMesaContext any = OSMesaCreateContextAttribs(attrs, nullptr)) {
            unsigned char px[4];
            if (OSMesaMakeCurrent(any, px, GL_UNSIGNED_BYTE, 1, 1))
                if (const auto* v = glGetString(GL_VERSION)) found = reinterpret_cast<const char*>(v);
            OSMesaDestroyContext(any);
        }
        throw UnsupportedError("render: OSMesa cannot make an OpenGL 4.3 core context (shader "
                               "storage buffers); found OpenGL " + found +
                               ". Use --cpu, or install Debian's libosmesa6 (Mesa llvmpipe)");
    }
    m_impl->ctx = ctx;
    m_impl->osmesaBuffer.assign(4, 0);
    if (!OSMesaMakeCurrent(ctx, m_impl->osmesaBuffer.data(), GL_UNSIGNED_BYTE, 1, 1))
        throw UnsupportedError("render: OSMesaMakeCurrent failed");
    GLint64 block = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
    m_impl->maxBlock = std::uint64_t(block);
    glGenVertexArrays(1, &m_impl->vao);
    checkGl("context set-up");
}

GlRenderer::~GlRenderer() = default;

std::string GlRenderer::version() const {
    return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

std::string GlRenderer::rendererName() const {
    return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

std::uint64_t GlRenderer::maxStorageBlockBytes() const { return m_impl->maxBlock; }

const GlFrameStats& GlRenderer::stats() const { return m_impl->stats; }

void GlRenderer::limitTileIntervals(std::uint64_t intervals) {
    m_impl->tileCap = intervals;
    m_impl->hasModel = false; // upload again at the next render
}

void GlRenderer::Impl::makeCurrent() {
    if (!OSMesaMakeCurrent(ctx, osmesaBuffer.data(), GL_UNSIGNED_BYTE, 1, 1))
        throw UnsupportedError("render: OSMesaMakeCurrent failed");
}

namespace {
std::vector<std::string> sortedDefines(const Scene& scene) {
    auto defines = scene.features.defines();
    std::sort(defines.begin(), defines.end());
    return defines;
}
} // namespace

RenderedImage GlRenderer::render(const StackGrid& grid, const Scene& scene) {
    auto& m = *m_impl;
    m.makeCurrent();
    GlFrameStats st;
    const auto t = Clock::now();
    const std::size_t fp = fingerprint(grid);
    if (!m.hasModel || m.modelFingerprint != fp) m.uploadModel(grid, fp);
    if (scene.features.boreholes && !m.flagBuf) m.uploadFlags(grid.cellFlags(), grid.cellCount());
    m.uploadShades(scene);
    st.uploadMs = msSince(t);
    const auto defines = sortedDefines(scene);
    const unsigned tiles = unsigned(m.tileBufs.size());
    const GLuint ray = m.program(detail::rayPassShader(defines, tiles), "ray-pass", st.compileMs);
    glUseProgram(ray);
    glUniform1uiv(loc(ray, "tileFirstRow"), GLsizei(tiles), m.tileFirstRow.data());
    glUniform1uiv(loc(ray, "tileMatBase"), GLsizei(tiles), m.tileMatBase.data());
    glUniform1uiv(loc(ray, "tileTopBase"), GLsizei(tiles), m.tileTopBase.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, m.cellTopBuf);
    for (unsigned k = 0; k < tiles; ++k)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3 + k, m.tileBufs[k]);
    st.defines = defines;
    st.tiles = tiles;
    return m.frame(scene, ray, st);
}

RenderedImage GlRenderer::render(const quadstack::QuadStack& qs,
                                 const quadstack::RayBounds& bounds, const Scene& scene) {
    if (scene.features.stepped)
        throw UnsupportedError("render: a QuadStack is ray cast in exact mode only; render its "
                               "stacks for the stepped mode");
    auto& m = *m_impl;
    m.makeCurrent();
    GlFrameStats st;
    const auto t = Clock::now();
    const std::size_t fp = fingerprint(qs);
    if (!m.hasModel || m.modelFingerprint != fp) m.uploadQuadStack(qs, bounds, fp);
    if (scene.features.boreholes && !m.flagBuf) m.uploadFlags(qs.cellFlags(), qs.cellCount());
    m.uploadShades(scene);
    st.uploadMs = msSince(t);
    auto defines = sortedDefines(scene);
    const GLuint ray =
        m.program(detail::quadStackRayPassShader(defines, m.qsBlock), "QuadStack ray-pass",
                  st.compileMs);
    glUseProgram(ray);
    // As bits: libOSMesa exports no glUniform1d.
    const auto step = std::bit_cast<std::uint64_t>(m.qsStep);
    glUniform2ui(loc(ray, "qsStepBits"), GLuint(step), GLuint(step >> 32));
    glUniform1ui(loc(ray, "qsBlock"), m.qsBlock);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, m.cellTopBuf);
    for (unsigned k = 0; k < m.qsBufs.size(); ++k)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3 + k, m.qsBufs[k]);
    st.defines = detail::quadStackDefines(std::move(defines));
    return m.frame(scene, ray, st);
}

RenderedImage GlRenderer::Impl::frame(const Scene& scene, GLuint ray, GlFrameStats& st) {
    const auto& cam = scene.camera;
    ensureFramebuffers(cam.width, cam.height);
    const GLuint compose = program(
        detail::composePassShader(sortedDefines(scene),
                                  scene.features.shading ? scene.kernel / 2 : 0),
        "compose", st.compileMs);

    // Ray pass.
    auto t = Clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, rayFbo);
    glViewport(0, 0, GLsizei(cam.width), GLsizei(cam.height));
    glUseProgram(ray);
    setCamera(ray, scene);
    glUniform3f(loc(ray, "boxHi"), float(scene.boxHi.x), float(scene.boxHi.y), float(scene.boxHi.z));
    glUniform2f(loc(ray, "cellSize"), float(scene.dx), float(scene.dy));
    glUniform2i(loc(ray, "gridSize"), GLint(scene.nx), GLint(scene.ny));
    glUniform1f(loc(ray, "zScale"), float(scene.zScale));
    glUniform1f(loc(ray, "stepLength"), float(scene.stepLength));
    if (scene.features.boreholes)
        glUniform1f(loc(ray, "contextOpacity"), float(scene.contextOpacity));
    if (scene.features.sections) {
        if (scene.planes.size() > std::size_t(detail::kMaxPlanes))
            throw UnsupportedError("render (OpenGL): at most " +
                                   std::to_string(detail::kMaxPlanes) + " cutting planes");
        std::vector<float> pts, nrm;
        for (const auto& p : scene.planes) {
            pts.insert(pts.end(), {float(p.point.x), float(p.point.y), float(p.point.z)});
            nrm.insert(nrm.end(), {float(p.normal.x), float(p.normal.y), float(p.normal.z)});
        }
        glUniform1i(loc(ray, "planeCount"), GLint(scene.planes.size()));
        glUniform3fv(loc(ray, "planePoint"), GLsizei(scene.planes.size()), pts.data());
        glUniform3fv(loc(ray, "planeNormal"), GLsizei(scene.planes.size()), nrm.data());
    }
    if (scene.features.cutaway)
        glUniform3f(loc(ray, "cutawayHalf"), float(scene.cutawayHalf.x), float(scene.cutawayHalf.y),
                    float(scene.cutawayHalf.z));
    if (scene.features.drape) {
        const auto& d = *scene.drape;
        uploadDrape(scene.drape);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, drapeTex);
        glUniform1i(loc(ray, "drapeTex"), 0);
        glUniform2f(loc(ray, "drapeOrigin"), float(d.grid.x0), float(d.grid.y0));
        glUniform2f(loc(ray, "drapeSize"), float(d.grid.dx * d.grid.nx), float(d.grid.dy * d.grid.ny));
        glUniform2i(loc(ray, "drapePixels"), GLint(d.grid.nx), GLint(d.grid.ny));
        glUniform1f(loc(ray, "drapeBlend"), float(d.blend));
    }
    if (scene.features.vectors) {
        uploadVectors(scene.vectors);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, vectorTex);
        glUniform1i(loc(ray, "vectorTex"), 1);
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, shadeBuf);
    if (scene.features.boreholes) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, flagBuf);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    checkGl("ray pass");
    st.rayPassMs = msSince(t);

    // Compose pass: shading and background.
    t = Clock::now();
    glBindFramebuffer(GL_FRAMEBUFFER, outFbo);
    glUseProgram(compose);
    setCamera(compose, scene);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, colourTex);
    glUniform1i(loc(compose, "colourTex"), 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, depthTex);
    glUniform1i(loc(compose, "depthTex"), 1);
    glUniform3f(loc(compose, "background"), float(scene.background.r), float(scene.background.g),
                float(scene.background.b));
    glUniform1i(loc(compose, "transparentBackground"), scene.transparentBackground ? 1 : 0);
    if (scene.features.shading) {
        glUniform1f(loc(compose, "ambient"), float(scene.ambient));
        glUniform1f(loc(compose, "diffuse"), float(scene.diffuse));
        glUniform3f(loc(compose, "lightDir"), float(scene.light.x), float(scene.light.y),
                    float(scene.light.z));
    }
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glFinish();
    checkGl("compose pass");
    st.composeMs = msSince(t);

    // Read back, flipping GL's bottom-up rows.
    t = Clock::now();
    RenderedImage img;
    img.width = cam.width;
    img.height = cam.height;
    const std::size_t w = cam.width, h = cam.height;
    std::vector<std::uint8_t> rgba(4 * w * h);
    std::vector<float> depth(w * h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, GLsizei(w), GLsizei(h), GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glBindFramebuffer(GL_FRAMEBUFFER, rayFbo);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, GLsizei(w), GLsizei(h), GL_RED, GL_FLOAT, depth.data());
    checkGl("read back");
    img.rgba.resize(rgba.size());
    img.depth.resize(depth.size());
    for (std::size_t y = 0; y < h; ++y) {
        std::memcpy(&img.rgba[4 * w * y], &rgba[4 * w * (h - 1 - y)], 4 * w);
        std::memcpy(&img.depth[w * y], &depth[w * (h - 1 - y)], 4 * w);
    }
    st.readbackMs = msSince(t);

    for (const auto& [name, bytes] : bufferBytes) {
        st.buffers.push_back(name);
        st.bufferBytes += bytes;
    }
    st.bufferBytes += std::uint64_t(w) * h * (16 + 4 + 4); // the three framebuffer textures
    if (scene.features.vectors) {
        st.buffers.push_back("vector_texture");
        st.bufferBytes += std::uint64_t(w) * h * 16;
    }
    if (scene.features.drape) {
        st.buffers.push_back("drape_texture");
        st.bufferBytes += drapeBytes;
    }
    stats = std::move(st);
    return img;
}

} // namespace strata::render
