#include "io/common/NetcdfText.hpp"

#include "io/common/InputLimits.hpp"
#include "strata/util/Error.hpp"

#include <algorithm>

namespace strata::io {

int defineStrings(const NetcdfFile& file, const std::string& name, int dim,
                  const std::vector<std::string>& values) {
    std::size_t width = 1; // a zero-length dimension would turn into an unlimited one
    for (const auto& v : values) width = std::max(width, v.size());
    int strlenDim = -1;
    const std::string dimName = name + kStrlenSuffix;
    file.check(nc_def_dim(file.id(), dimName.c_str(), width, &strlenDim),
               "cannot define dimension " + dimName);
    const int dims[2] = {dim, strlenDim};
    int var = -1;
    file.check(nc_def_var(file.id(), name.c_str(), NC_CHAR, 2, dims, &var),
               "cannot define variable " + name);
    if (!values.empty()) file.checksum(var);
    return var;
}

void putStrings(const NetcdfFile& file, int var, const std::vector<std::string>& values) {
    if (values.empty()) return;
    auto dims = file.varDims(var);
    const std::size_t width = file.dimLength(dims.at(1));
    std::string block(values.size() * width, '\0');
    for (std::size_t k = 0; k < values.size(); ++k)
        std::copy(values[k].begin(), values[k].end(), block.begin() + std::ptrdiff_t(k * width));
    file.check(nc_put_var_text(file.id(), var, block.data()),
               "cannot write variable " + file.varName(var));
}

namespace {
std::vector<std::string> readVlenStrings(const NetcdfFile& file, int var, std::size_t count) {
    std::vector<char*> raw(count, nullptr);
    if (count)
        file.checkRead(nc_get_var_string(file.id(), var, raw.data()), var);
    std::vector<std::string> out;
    out.reserve(count);
    for (char* s : raw) out.emplace_back(s ? s : "");
    if (count) nc_free_string(count, raw.data());
    return out;
}
} // namespace

std::vector<std::string> readStrings(const NetcdfFile& file, int var, std::size_t count) {
    const std::string name = file.varName(var);
    const nc_type type = file.varType(var);
    const auto dims = file.varDims(var);
    if (type == NC_STRING && dims.size() == 1) return readVlenStrings(file, var, count);
    if (type != NC_CHAR || dims.size() != 2)
        throw ParseError(file.name().string() + ": variable '" + name +
                         "' is neither char(n, " + name + kStrlenSuffix +
                         ") nor string(n); expected text");
    const std::size_t width = file.dimLength(dims[1]);
    if (file.dimLength(dims[0]) != count)
        throw ParseError(file.name().string() + ": variable '" + name + "' has " +
                         std::to_string(file.dimLength(dims[0])) + " strings, expected " +
                         std::to_string(count));
    const std::string what = "variable '" + name + "'";
    checkDecodedSize(file.name(), checkedProduct({count, width}, what.c_str()), true,
                     what.c_str());
    std::string block(count * width, '\0');
    if (!block.empty())
        file.checkRead(nc_get_var_text(file.id(), var, block.data()), var);
    std::vector<std::string> out;
    out.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
        std::string s = block.substr(k * width, width);
        s.erase(std::find(s.begin(), s.end(), '\0'), s.end()); // NUL padding ends the text
        out.push_back(std::move(s));
    }
    return out;
}

} // namespace strata::io
