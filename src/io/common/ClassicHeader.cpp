// A bounds-checked walk over a classic NetCDF header (the CDF-1/2/5 grammar of the NetCDF
// file format specification), computing where the variables' data end.

#include "io/common/ClassicHeader.hpp"

#include "strata/util/Error.hpp"

#include <algorithm>
#include <fstream>
#include <vector>

namespace strata::io::detail {

namespace {

constexpr std::size_t kMaxHeaderBytes = std::size_t(4) << 20;
constexpr std::uint32_t kDimensionTag = 0x0A, kVariableTag = 0x0B, kAttributeTag = 0x0C;

/// Thrown inside the walk; `pastRead` = it ran past the bytes read (not a proof of damage
/// unless they are the whole file); `forged` = no NetCDF file has this, e.g. a length past the
/// end of the file (libnetcdf refuses it too, but only after allocating what it declares).
struct BadHeader {
    bool pastRead = false;
    std::string problem;
    bool forged = false;
};

class HeaderCursor {
  public:
    /// A cursor over the first bytes of a header (after the magic) of a file that has
    /// `fileRest` bytes after the magic.
    HeaderCursor(std::vector<std::uint8_t> bytes, int version, std::uint64_t fileRest)
        : m_bytes(std::move(bytes)), m_version(version),
          m_fileRest(std::max<std::uint64_t>(fileRest, m_bytes.size())) {}

    std::uint64_t be(std::size_t n) {
        need(n);
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < n; ++i)
            v = (v << 8) | m_bytes[m_pos + i];
        m_pos += n;
        return v;
    }
    std::uint64_t u32() { return be(4); }
    /// NON_NEG: 64-bit in CDF-5, else 32-bit.
    std::uint64_t count() { return be(m_version == 5 ? 8 : 4); }
    /// OFFSET: 32-bit in CDF-1, else 64-bit.
    std::uint64_t offset() { return be(m_version == 1 ? 4 : 8); }
    void skip(std::uint64_t n) {
        const std::uint64_t padded = (n + 3) / 4 * 4;
        if (padded < n)
            throw BadHeader{false, "a length overflows", true};
        need(padded);
        m_pos += std::size_t(padded);
    }
    void skipName() { skip(count()); }
    /// Read a name (for messages: bytes outside printable ASCII become '?', at most 64 kept).
    std::string name() {
        const auto n = count();
        const std::size_t start = m_pos;
        skip(n); // bounds-checked: the name lies inside the bytes read
        std::string out;
        for (std::size_t k = 0; k < std::min<std::uint64_t>(n, 64); ++k) {
            const auto c = m_bytes[start + k];
            out += c >= 0x20 && c < 0x7f ? char(c) : '?';
        }
        return n > 64 ? out + "..." : out;
    }
    /// Skip an attribute list (ABSENT or NC_ATTRIBUTE nelems [attr ...]).
    void skipAttributes() {
        const auto tag = u32();
        const auto n = count();
        // An empty list may carry any tag: libnetcdf reads the tag only when the count is
        // not 0, so a walk that stopped here would leave the rest to libnetcdf unchecked.
        if (tag != kAttributeTag && n != 0)
            throw BadHeader{false, "an attribute list has tag " + std::to_string(tag)};
        needItems(n, 2 * countBytes() + 4);
        for (std::uint64_t a = 0; a < n; ++a) {
            skipName();
            const auto width = typeSize(u32());
            const auto values = count();
            if (values > UINT64_MAX / width)
                throw BadHeader{false, "an attribute length overflows", true};
            skip(values * width);
        }
    }
    static std::uint64_t typeSize(std::uint64_t type) {
        switch (type) {
        case 1:
        case 2:
        case 7:
            return 1; // byte, char, ubyte
        case 3:
        case 8:
            return 2; // short, ushort
        case 4:
        case 5:
        case 9:
            return 4; // int, float, uint
        case 6:
        case 10:
        case 11:
            return 8; // double, int64, uint64
        default:
            throw BadHeader{false, "unknown type " + std::to_string(type), true};
        }
    }

    /// A list of `n` entries of at least `minBytes` each must fit in the rest of the header
    /// (netCDF allocates for `n` before reading them).
    void needItems(std::uint64_t n, std::uint64_t minBytes) const {
        // Past the bytes read is proof of damage only if they are the whole file; past the
        // end of the file is, whatever was read.
        if (n > (m_bytes.size() - m_pos) / minBytes)
            throw BadHeader{true, "a list of " + std::to_string(n) + " entries runs past the end",
                            n > (m_fileRest - m_pos) / minBytes};
    }
    /// Bytes of a NON_NEG count.
    std::uint64_t countBytes() const { return m_version == 5 ? 8 : 4; }

  private:
    void need(std::uint64_t n) const {
        if (n > m_bytes.size() - m_pos)
            throw BadHeader{true, "the header ends early", n > m_fileRest - m_pos};
    }
    std::vector<std::uint8_t> m_bytes;
    std::size_t m_pos = 0;
    int m_version = 1;
    std::uint64_t m_fileRest = 0;
};

std::uint64_t times(std::uint64_t a, std::uint64_t b) {
    if (b != 0 && a > UINT64_MAX / b)
        throw BadHeader{false, "a variable size overflows 64 bits", true};
    return a * b;
}

std::vector<std::uint64_t> readDims(HeaderCursor& h) {
    const auto tag = h.u32();
    const auto n = h.count();
    if (tag != kDimensionTag && n != 0) // any tag on an empty list, as libnetcdf reads it
        throw BadHeader{false, "the dimension list has tag " + std::to_string(tag)};
    h.needItems(n, 2 * h.countBytes());
    std::vector<std::uint64_t> dims;
    for (std::uint64_t d = 0; d < n; ++d) {
        h.skipName();
        dims.push_back(h.count());
    }
    return dims;
}

std::uint64_t dataEnd(HeaderCursor& h) {
    std::uint64_t numrecs = h.count();
    if (numrecs == 0xFFFFFFFFu)
        numrecs = 0; // STREAMING: the record count is not known
    const auto dims = readDims(h);
    h.skipAttributes();
    const auto tag = h.u32();
    const auto n = h.count();
    if (tag != kVariableTag && n != 0) // any tag on an empty list, as libnetcdf reads it
        throw BadHeader{false, "the variable list has tag " + std::to_string(tag)};
    h.needItems(n, 4 * h.countBytes() + 8);
    struct Var {
        std::uint64_t begin, size;
        bool record;
    };
    std::vector<Var> vars;
    std::uint64_t recordSize = 0;
    for (std::uint64_t v = 0; v < n; ++v) {
        const std::string name = h.name();
        const auto rank = h.count();
        h.needItems(rank, h.countBytes());
        std::uint64_t labels = 1;
        bool record = false;
        for (std::uint64_t r = 0; r < rank; ++r) {
            const auto id = h.count();
            if (id >= dims.size())
                throw BadHeader{false,
                                "variable '" + name + "' uses dimension id " +
                                    std::to_string(id) + ", but the header defines " +
                                    std::to_string(dims.size()) + " dimensions" +
                                    (dims.empty() ? ""
                                                  : " (ids 0 to " +
                                                        std::to_string(dims.size() - 1) + ")"),
                                true};
            if (dims[id] == 0 && r == 0)
                record = true; // the unlimited dimension
            else
                labels = times(labels, dims[id]);
        }
        h.skipAttributes();
        const auto width = HeaderCursor::typeSize(h.u32());
        h.count(); // vsize: recomputed, it saturates for large CDF-1/2 variables
        const auto begin = h.offset();
        const auto bytes = times(labels, width);
        vars.push_back({begin, bytes, record});
        if (record)
            recordSize += (bytes + 3) / 4 * 4;
    }
    std::uint64_t end = 0;
    for (const auto& v : vars) {
        std::uint64_t e = v.begin;
        if (!v.record)
            e = v.begin + v.size;
        else if (numrecs > 0)
            e = v.begin + times(numrecs - 1, recordSize) + v.size;
        if (e < v.begin)
            throw BadHeader{false, "a variable ends past 2^64 bytes", true};
        end = std::max(end, e);
    }
    return end;
}

} // namespace

void refuseInvalidClassicHeader(const std::filesystem::path& path, const ClassicHeader& header) {
    if (header.status == ClassicHeader::Status::Invalid)
        throw ParseError(path.string() + ": the classic NetCDF header is damaged (" +
                         header.problem + "): the file is " +
                         (header.pastEnd ? "truncated or not NetCDF" : "damaged or forged"));
}

ClassicHeader inspectClassicHeader(const std::filesystem::path& path) {
    ClassicHeader out;
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return out;
    // Every NetCDF file is opened through here: a NetCDF-4 file costs a read of 4 bytes.
    char magic[4] = {};
    in.read(magic, 4);
    if (in.gcount() < 4 || magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F')
        return out;
    const int version = magic[3];
    if (version != 1 && version != 2 && version != 5)
        return out;
    std::error_code ec;
    const auto fileSize = std::filesystem::file_size(path, ec);
    std::vector<std::uint8_t> bytes(4 + std::size_t(std::min<std::uintmax_t>(
                                            ec ? kMaxHeaderBytes : fileSize, kMaxHeaderBytes)));
    std::copy(magic, magic + 4, bytes.begin());
    in.read(reinterpret_cast<char*>(bytes.data()) + 4, std::streamsize(bytes.size() - 4));
    bytes.resize(4 + std::size_t(in.gcount()));
    const bool wholeFile = in.peek() == std::char_traits<char>::eof();
    HeaderCursor h(std::vector<std::uint8_t>(bytes.begin() + 4, bytes.end()), version,
                   ec ? 0 : std::uint64_t(fileSize) - 4);
    try {
        out.dataEnd = dataEnd(h);
        out.status = ClassicHeader::Status::Valid;
    } catch (const BadHeader& e) {
        // Proof of damage: a header running past the end of the file, or one no NetCDF file
        // has (which libnetcdf refuses only after allocating for the rest). Anything else the
        // netCDF library judges itself.
        out.pastEnd = e.pastRead && wholeFile;
        out.status = out.pastEnd || e.forged ? ClassicHeader::Status::Invalid
                                             : ClassicHeader::Status::Unchecked;
        out.problem = e.problem;
    }
    return out;
}

} // namespace strata::io::detail
