#include "strata/io/image/ImageRead.hpp"

#include "strata/util/Error.hpp"

#include <OpenImageIO/imagebuf.h>

namespace strata::io {

RgbaPixels readImageRgba(const std::filesystem::path& path) {
    OIIO::ImageBuf buf(path.string());
    if (!buf.init_spec(path.string(), 0, 0))
        throw IoError(path.string() + ": cannot open the image (" + buf.geterror() + ")");
    const auto& spec = buf.spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.width > 16384 || spec.height > 16384)
        throw ValueError(path.string() + ": image of " + std::to_string(spec.width) + "x" +
                         std::to_string(spec.height) + " pixels; at most 16384 on a side");
    if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8))
        throw IoError(path.string() + ": cannot decode the image (" + buf.geterror() + ")");
    RgbaPixels out;
    out.width = std::uint32_t(spec.width);
    out.height = std::uint32_t(spec.height);
    const int ch = spec.nchannels;
    std::vector<std::uint8_t> raw(std::size_t(spec.width) * spec.height * std::size_t(ch));
    buf.get_pixels(OIIO::ROI(0, spec.width, 0, spec.height, 0, 1, 0, ch), OIIO::TypeDesc::UINT8,
                   raw.data());
    out.rgba.resize(std::size_t(out.width) * out.height * 4);
    for (std::size_t p = 0; p < std::size_t(out.width) * out.height; ++p) {
        const std::uint8_t* s = &raw[p * std::size_t(ch)];
        std::uint8_t* d = &out.rgba[4 * p];
        d[0] = s[0];
        d[1] = ch >= 3 ? s[1] : s[0];
        d[2] = ch >= 3 ? s[2] : s[0];
        d[3] = ch == 4 ? s[3] : ch == 2 ? s[1] : 255;
    }
    return out;
}

} // namespace strata::io
