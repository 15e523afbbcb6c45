#include "strata/srs/Transform.hpp"

#include "Codec_detail.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>
#include <optional>
#include <string>

namespace strata::srs {

struct Transform::Impl {
    Impl(const Srs& f, const Srs& t) : from(f), to(t) {
        if (from == to) {
            return;
        }
        const std::string context = "convert " + from.shortId() + " -> " + to.shortId();
        if (!from.isConvertible()) {
            detail::throwNotConvertible(from, context);
        }
        if (!to.isConvertible()) {
            detail::throwNotConvertible(to, context);
        }
        source.emplace(from);
        target.emplace(to);
    }

    Coord3 apply(const Coord3& p) const {
        return source ? target->fromGeodetic(source->toGeodetic(p)) : p;
    }

    Srs from;
    Srs to;
    std::optional<detail::Codec> source; ///< empty for the identity
    std::optional<detail::Codec> target; ///< empty for the identity
};

Transform::Transform(const Srs& from, const Srs& to)
    : m_impl(std::make_shared<const Impl>(from, to)) {}

const Srs& Transform::source() const { return m_impl->from; }

const Srs& Transform::target() const { return m_impl->to; }

bool Transform::isIdentity() const { return !m_impl->source; }

Transform Transform::inverse() const { return Transform(m_impl->to, m_impl->from); }

Coord3 Transform::apply(const Coord3& p) const { return m_impl->apply(p); }

void Transform::apply(std::span<Coord3> points) const {
    apply(std::span<const Coord3>(points), points);
}

void Transform::apply(std::span<const Coord3> in, std::span<Coord3> out) const {
    if (in.size() != out.size()) {
        throw ValueError("Transform::apply: " + std::to_string(in.size()) + " input points but " +
                         std::to_string(out.size()) + " output slots; sizes must be equal");
    }
    if (isIdentity()) {
        if (in.data() != out.data()) {
            std::copy(in.begin(), in.end(), out.begin());
        }
        return;
    }
    for (std::size_t i = 0; i < in.size(); ++i) {
        try {
            out[i] = m_impl->apply(in[i]);
        } catch (const ValueError& e) {
            throw ValueError("point " + std::to_string(i) + " (" + source().shortId() + " -> " +
                             target().shortId() + "): " + e.what());
        }
    }
}

Coord3 convert(const Srs& from, const Srs& to, const Coord3& p) {
    return Transform(from, to).apply(p);
}

Geodetic toGeodetic(const Srs& srs, const Coord3& p) { return detail::Codec(srs).toGeodetic(p); }

Coord3 fromGeodetic(const Srs& srs, const Geodetic& g) {
    return detail::Codec(srs).fromGeodetic(g);
}

} // namespace strata::srs
