#include "strata/core/OffsetArray.hpp"

namespace strata {

OffsetWidth offsetWidthFor(std::uint64_t intervalCount, std::uint64_t narrowLimit) {
    return intervalCount <= narrowLimit ? OffsetWidth::Narrow32 : OffsetWidth::Wide64;
}

OffsetArray::OffsetArray(std::size_t count, OffsetWidth width) : m_width(width) {
    if (width == OffsetWidth::Narrow32)
        m_narrow.assign(count, 0);
    else
        m_wide.assign(count, 0);
}

bool operator==(const OffsetArray& a, const OffsetArray& b) {
    if (a.size() != b.size()) return false;
    if (a.width() == b.width()) return a.m_narrow == b.m_narrow && a.m_wide == b.m_wide;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k] != b[k]) return false;
    return true;
}

} // namespace strata
