#pragma once
/// @file OffsetArray.hpp
/// @brief Stack start offsets, ncells + 1 entries, 32-bit until the interval count needs 64.

#include <cstdint>
#include <span>
#include <vector>

namespace strata {

/// Width of the stored offsets.
enum class OffsetWidth : std::uint8_t {
    Narrow32, ///< uint32 offsets: at most 2^32 - 1 intervals
    Wide64,   ///< uint64 offsets: any interval count
};

/// The width needed for this many intervals; `narrowLimit` (default 2^32 - 1) is the largest
/// count 32-bit offsets may hold, and is a parameter only so tests can exercise the switch.
OffsetWidth offsetWidthFor(std::uint64_t intervalCount,
                           std::uint64_t narrowLimit = UINT32_MAX);

/// Offsets of each stack into the interval arrays: stack c spans [at(c), at(c+1)).
/// Stored as uint32 or uint64, chosen once at construction.
class OffsetArray {
  public:
    OffsetArray() = default;
    /// Allocate `count` zero offsets of the given width.
    OffsetArray(std::size_t count, OffsetWidth width);

    /// Offset number k (no bounds check).
    std::uint64_t operator[](std::size_t k) const {
        return m_width == OffsetWidth::Narrow32 ? m_narrow[k] : m_wide[k];
    }
    /// Set offset number k (no bounds check; caller guarantees it fits the width).
    void set(std::size_t k, std::uint64_t value) {
        if (m_width == OffsetWidth::Narrow32)
            m_narrow[k] = static_cast<std::uint32_t>(value);
        else
            m_wide[k] = value;
    }
    /// Number of offsets (ncells + 1).
    std::size_t size() const { return m_width == OffsetWidth::Narrow32 ? m_narrow.size() : m_wide.size(); }
    /// Storage width.
    OffsetWidth width() const { return m_width; }
    /// Bytes of storage.
    std::size_t bytes() const { return size() * (m_width == OffsetWidth::Narrow32 ? 4 : 8); }
    /// The 32-bit offsets (empty unless width() is Narrow32).
    std::span<const std::uint32_t> narrow() const { return m_narrow; }
    /// The 64-bit offsets (empty unless width() is Wide64).
    std::span<const std::uint64_t> wide() const { return m_wide; }

    friend bool operator==(const OffsetArray& a, const OffsetArray& b);

  private:
    OffsetWidth m_width = OffsetWidth::Narrow32;
    std::vector<std::uint32_t> m_narrow;
    std::vector<std::uint64_t> m_wide;
};

} // namespace strata
