#pragma once
// Helpers of the io/borehole tests: data folders, finding holes, expecting errors.

#include "strata/field/BoreholeLog.hpp"

#include <gtest/gtest.h>

#include <exception>
#include <filesystem>
#include <string>

namespace strata::test {

/// Folder of the test files committed beside the tests.
inline std::filesystem::path boreholeTestData() { return STRATA_BOREHOLE_TEST_DATA; }

/// Folder of the real data sets (../shared/data/real of the checkout); may be missing.
inline std::filesystem::path realData() { return STRATA_REAL_DATA_DIR; }

/// The hole with this id (fails the test and throws if absent).
inline const field::Borehole& hole(const field::BoreholeSet& set, const std::string& id) {
    for (const auto& h : set.holes)
        if (h.id == id)
            return h;
    ADD_FAILURE() << "no borehole " << id;
    throw std::runtime_error("no borehole " + id);
}

/// The message of the E that `f` throws (a test failure if it throws nothing or another type).
template <class E, class F> std::string errorOf(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

/// Depth tolerance of the tests, metres.
inline constexpr double kTolM = 1e-9;

} // namespace strata::test
