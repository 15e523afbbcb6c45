#pragma once
// Shared fixtures of the stack NetCDF tests: hand-made grids and small netCDF C API helpers
// for forging files.

#include "strata/core/StackGridBuilder.hpp"
#include "strata/io/netcdf/StackNetcdf.hpp"
#include "strata/util/Error.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace strata::io::testutil {

/// Throw (failing the test) unless a netCDF call succeeded.
inline void ncOk(int status, const std::string& what) {
    if (status != NC_NOERR) throw std::runtime_error(what + ": " + nc_strerror(status));
}

/// Run `write` with a progress callback and expect what every NetCDF writer reports: stage
/// "writing", 0 first, 1 last, never falling, at least one report between.
template <class Write> void expectWriteProgress(Write write) {
    std::vector<double> seen;
    write([&](std::string_view stage, double f) {
        EXPECT_EQ(stage, "writing");
        seen.push_back(f);
    });
    ASSERT_GE(seen.size(), 3u);
    EXPECT_EQ(seen.front(), 0.0);
    EXPECT_EQ(seen.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}

/// A small projected grid with a nontrivial origin.
inline Grid2D smallGrid(std::uint32_t nx, std::uint32_t ny, std::string srs = "EPSG:28992") {
    return Grid2D{155000.25, 463000.5, 10.0, 5.0, nx, ny, std::move(srs)};
}

/// Unknown plus three materials, with and without colours, names that need CF sanitising.
inline MaterialTable sampleMaterials() {
    MaterialTable t;
    t.add({"clay", "1", Rgb{0, 146, 0}});
    t.add({"fine sand", "2", std::nullopt});
    t.add({"gravel/coarse (wet)", "AGS:GR", Rgb{255, 200, 7}});
    return t;
}

/// A deterministic grid whose stacks have 0 to 4 intervals; `emptyEvery` > 0 makes every
/// emptyEvery-th stack empty.
inline StackGrid patternGrid(std::uint32_t nx, std::uint32_t ny, std::uint32_t emptyEvery = 0,
                             std::uint64_t narrowLimit = UINT32_MAX) {
    StackGridBuilder b(smallGrid(nx, ny), -31.25, sampleMaterials());
    for (std::uint64_t c = 0; c < std::uint64_t(nx) * ny; ++c) {
        std::size_t n = (emptyEvery && c % emptyEvery == 0) ? 0 : 1 + (c * 7 + 3) % 4;
        std::vector<MaterialId> m;
        std::vector<float> top;
        float z = 0.0f;
        for (std::size_t k = 0; k < n; ++k) {
            m.push_back(static_cast<MaterialId>(1 + (c + k) % 3));
            // Odd increments, so a rounding anywhere on the way would show.
            z += 0.3f + 0.0137f * float(c % 11) + float(k) * 1.7f;
            top.push_back(z);
        }
        b.appendStack(m, top);
    }
    return b.finish(narrowLimit);
}

/// Run a shell command, returning its output (stdout and stderr) and exit status.
inline std::string runCommand(const std::string& command, int& status) {
    std::FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    std::string out;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    status = ::pclose(pipe);
    return out;
}

/// True if a program is on PATH.
inline bool haveProgram(const std::string& name) {
    return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

/// A file opened for in-place edits with the netCDF C API (closed by the destructor).
class EditFile {
  public:
    /// Open for writing.
    explicit EditFile(const std::filesystem::path& path) {
        ncOk(nc_open(path.c_str(), NC_WRITE, &m_id), "open " + path.string());
    }
    ~EditFile() { nc_close(m_id); }
    EditFile(const EditFile&) = delete;
    EditFile& operator=(const EditFile&) = delete;
    /// ncid.
    int id() const { return m_id; }
    /// Variable id by name (throws if missing).
    int var(const std::string& name) const {
        int v = -1;
        ncOk(nc_inq_varid(m_id, name.c_str(), &v), "find " + name);
        return v;
    }
    /// Overwrite one value of a variable (memory of the variable's own type).
    template <class T> void put(const std::string& name, std::size_t index, T value) {
        ncOk(nc_put_var1(m_id, var(name), &index, &value), "write " + name);
    }
    /// Read one value of a variable.
    template <class T> T get(const std::string& name, std::size_t index) const {
        T value{};
        ncOk(nc_get_var1(m_id, var(name), &index, &value), "read " + name);
        return value;
    }

  private:
    int m_id = -1;
};

/// Expect readStackNetcdf(path) to throw exactly an E (or subclass) whose message names the
/// file and contains `fragment`.
template <class E>
void expectReadError(const std::filesystem::path& path, const std::string& fragment) {
    try {
        (void)readStackNetcdf(path);
        ADD_FAILURE() << "reading " << path << " did not throw";
    } catch (const E& e) {
        std::string message = e.what();
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find(fragment), std::string::npos)
            << "expected '" << fragment << "' in: " << message;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type for " << path << ": " << e.what();
    }
}

} // namespace strata::io::testutil
