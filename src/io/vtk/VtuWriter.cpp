// The .vtu layout: XML header naming appended arrays by byte offset, then one raw block per
// array (a UInt64 byte count followed by the values), produced stack by stack so nothing the
// size of the model is held in memory besides the model.

#include "strata/io/vtk/VtuExport.hpp"

#include "strata/util/AtomicFile.hpp"
#include "strata/util/Error.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace strata::io {

namespace {
static_assert(std::endian::native == std::endian::little, "the writer emits little-endian data");

constexpr std::uint8_t kVtkHexahedron = 12;

/// Intervals of known material in a stack, the range of levels (interval boundaries) from
/// the bottom of the first known interval to the top of the last, and the points they need.
struct StackCounts {
    std::uint64_t cells = 0;
    std::size_t firstLevel = 0;
    std::size_t lastLevel = 0;
    std::uint64_t points = 0;
};

StackCounts countStack(const StackView& s) {
    StackCounts c;
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (s.material[k] == kUnknownMaterial) continue;
        if (!c.cells) c.firstLevel = k;
        c.lastLevel = k + 1;
        ++c.cells;
    }
    if (c.cells) c.points = 4 * (c.lastLevel - c.firstLevel + 1);
    return c;
}

/// Buffered binary output of one appended array.
class BlockWriter {
  public:
    explicit BlockWriter(std::ofstream& out) : m_out(out) {}
    template <class T> void put(T v) {
        const auto* p = reinterpret_cast<const char*>(&v);
        m_buf.insert(m_buf.end(), p, p + sizeof(T));
        if (m_buf.size() > (1 << 20)) flush();
    }
    void flush() {
        m_out.write(m_buf.data(), std::streamsize(m_buf.size()));
        m_buf.clear();
    }

  private:
    std::ofstream& m_out;
    std::vector<char> m_buf;
};

struct Array {
    std::string xml;                           // the DataArray element, offset filled in later
    std::uint64_t bytes;                       // payload size
    std::function<void(BlockWriter&)> emit;    // writes the payload
};

std::string xmlEscape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&') o += "&amp;";
        else if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

void emitPoints(const StackGrid& g, BlockWriter& w) {
    const auto& grid = g.grid();
    for (std::uint64_t c = 0; c < g.cellCount(); ++c) {
        auto s = g.stack(c);
        auto n = countStack(s);
        if (!n.cells) continue;
        auto ij = grid.cellIndex(c);
        const double xa = grid.x0 + ij.i * grid.dx, xb = grid.x0 + (ij.i + 1.0) * grid.dx;
        const double ya = grid.y0 + ij.j * grid.dy, yb = grid.y0 + (ij.j + 1.0) * grid.dy;
        for (std::size_t level = n.firstLevel; level <= n.lastLevel; ++level) {
            const double z = g.zBase() + (level ? double(s.top[level - 1]) : 0.0);
            for (auto [x, y] : {std::pair{xa, ya}, {xb, ya}, {xb, yb}, {xa, yb}}) {
                w.put(x);
                w.put(y);
                w.put(z);
            }
        }
    }
}

void emitConnectivity(const StackGrid& g, BlockWriter& w) {
    std::int64_t base = 0;
    for (std::uint64_t c = 0; c < g.cellCount(); ++c) {
        auto s = g.stack(c);
        auto n = countStack(s);
        if (!n.cells) continue;
        for (std::size_t k = 0; k < s.size(); ++k) {
            if (s.material[k] == kUnknownMaterial) continue;
            const std::int64_t bottom = base + 4 * std::int64_t(k - n.firstLevel), top = bottom + 4;
            for (int q = 0; q < 4; ++q) w.put(bottom + q);
            for (int q = 0; q < 4; ++q) w.put(top + q);
        }
        base += std::int64_t(n.points);
    }
}

template <class Value, class F> void emitPerCell(const StackGrid& g, BlockWriter& w, F valueOf) {
    for (std::uint64_t c = 0; c < g.cellCount(); ++c) {
        auto b = g.offsets()[c];
        auto s = g.stack(c);
        for (std::size_t k = 0; k < s.size(); ++k)
            if (s.material[k] != kUnknownMaterial) w.put(Value(valueOf(b + k)));
    }
}

std::string dataArray(const char* type, const std::string& name, int components) {
    std::string x = "<DataArray type=\"" + std::string(type) + "\"";
    if (!name.empty()) x += " Name=\"" + xmlEscape(name) + "\"";
    if (components > 1) x += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    return x + " format=\"appended\" offset=\"@\"/>";
}
} // namespace

VtuSummary writeVtu(const StackGrid& g, const std::filesystem::path& path) {
    VtuSummary sum;
    for (std::uint64_t c = 0; c < g.cellCount(); ++c) {
        auto n = countStack(g.stack(c));
        sum.cells += n.cells;
        sum.points += n.points;
    }
    std::vector<Array> points{{dataArray("Float64", "", 3), sum.points * 24,
                               [&](BlockWriter& w) { emitPoints(g, w); }}};
    std::vector<Array> cells{
        {dataArray("Int64", "connectivity", 1), sum.cells * 64,
         [&](BlockWriter& w) { emitConnectivity(g, w); }},
        {dataArray("Int64", "offsets", 1), sum.cells * 8,
         [&](BlockWriter& w) {
             for (std::uint64_t k = 1; k <= sum.cells; ++k) w.put(std::int64_t(8 * k));
         }},
        {dataArray("UInt8", "types", 1), sum.cells,
         [&](BlockWriter& w) {
             for (std::uint64_t k = 0; k < sum.cells; ++k) w.put(kVtkHexahedron);
         }}};
    std::vector<Array> cellData{{dataArray("Int32", "material", 1), sum.cells * 4,
                                 [&](BlockWriter& w) {
                                     emitPerCell<std::int32_t>(g, w, [&](std::uint64_t k) {
                                         return g.materialIds()[k];
                                     });
                                 }}};
    for (const auto& p : g.properties())
        cellData.push_back({dataArray("Float32", p.name, 1), sum.cells * 4, [&g, &p](BlockWriter& w) {
                                emitPerCell<float>(g, w, [&](std::uint64_t k) { return p.values[k]; });
                            }});
    // Material names as a VTK string array in ASCII (each string's character codes, then 0),
    // the form every VTK reader version accepts for strings.
    std::string names;
    for (const auto& m : g.materials().entries()) {
        for (unsigned char ch : m.name) names += std::to_string(int(ch)) + " ";
        names += "0 ";
    }
    std::string fieldXml = "        <DataArray type=\"String\" Name=\"material_names\" NumberOfTuples=\"" +
                           std::to_string(g.materials().size()) + "\" format=\"ascii\">\n          " +
                           names + "\n        </DataArray>\n";

    std::uint64_t offset = 0;
    auto placed = [&](std::vector<Array>& arrays) {
        std::string x;
        for (auto& a : arrays) {
            auto at = a.xml.find('@');
            x += "        " + a.xml.substr(0, at) + std::to_string(offset) + a.xml.substr(at + 1) + "\n";
            offset += 8 + a.bytes;
        }
        return x;
    };
    std::string header = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
    header += "    <FieldData>\n" + fieldXml + "    </FieldData>\n";
    header += "    <Piece NumberOfPoints=\"" + std::to_string(sum.points) + "\" NumberOfCells=\"" +
              std::to_string(sum.cells) + "\">\n";
    header += "      <Points>\n" + placed(points) + "      </Points>\n";
    header += "      <Cells>\n" + placed(cells) + "      </Cells>\n";
    header += "      <CellData Scalars=\"material\">\n" + placed(cellData) + "      </CellData>\n";
    header += "    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";

    AtomicFile file(path);
    {
        std::ofstream out(file.tempPath(), std::ios::binary);
        if (!out) throw IoError(path.string() + ": cannot write");
        out << header;
        BlockWriter w(out);
        for (auto* group : {&points, &cells, &cellData})
            for (auto& a : *group) {
                w.put(a.bytes);
                a.emit(w);
                w.flush();
            }
        out << "\n  </AppendedData>\n</VTKFile>\n";
        out.flush();
        if (!out) throw IoError(path.string() + ": write error (disk full?)");
    }
    file.commit();
    return sum;
}

} // namespace strata::io
