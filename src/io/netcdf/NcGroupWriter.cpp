#include "io/netcdf/NcGroupWriter.hpp"

#include <algorithm>

namespace strata::io {

NcGroupWriter NcGroupWriter::defineGroup(const char* name) const {
    int group = -1;
    m_group.check(nc_def_grp(id(), name, &group), std::string("cannot define group ") + name);
    return NcGroupWriter(m_group.group(group), m_deflateLevel);
}

void NcGroupWriter::putText(int var, const char* name, const std::string& value) const {
    m_group.check(nc_put_att_text(id(), var, name, value.size(), value.c_str()),
                  std::string("cannot write attribute ") + name);
}

void NcGroupWriter::putDouble(int var, const char* name, double value) const {
    m_group.check(nc_put_att_double(id(), var, name, NC_DOUBLE, 1, &value),
                  std::string("cannot write attribute ") + name);
}

void NcGroupWriter::putInt(int var, const char* name, long long value, nc_type type) const {
    m_group.check(nc_put_att_longlong(id(), var, name, type, 1, &value),
                  std::string("cannot write attribute ") + name);
}

int NcGroupWriter::defineDim(const char* name, std::size_t length) const {
    int dim = -1;
    m_group.check(nc_def_dim(id(), name, length, &dim),
                  std::string("cannot define dimension ") + name);
    return dim;
}

int NcGroupWriter::defineVar(const std::string& name, nc_type type, std::vector<int> dims) const {
    int var = -1;
    m_group.check(nc_def_var(id(), name.c_str(), type, int(dims.size()), dims.data(), &var),
                  "cannot define variable " + name);
    m_group.checksum(var); // every array: damage after writing is an error, not data
    return var;
}

void NcGroupWriter::compress(int var, std::size_t length) const {
    if (length == 0) return; // chunk sizes must be > 0
    const std::size_t chunk = std::min(length, kChunkValues);
    m_group.check(nc_def_var_chunking(id(), var, NC_CHUNKED, &chunk), "cannot set chunking");
    if (m_deflateLevel > 0)
        m_group.check(nc_def_var_deflate(id(), var, 1, 1, m_deflateLevel),
                      "cannot set compression");
}

int NcGroupWriter::defineArray(const std::string& name, nc_type type, int dim,
                               std::size_t length) const {
    const int var = defineVar(name, type, {dim});
    compress(var, length);
    return var;
}

void WriteProgress::start(std::uint64_t total) {
    m_total = total;
    m_done = 0;
    reportProgress(m_progress, "writing", 0.0);
}

void WriteProgress::advance(std::uint64_t values) {
    m_done += values;
    reportProgress(m_progress, "writing", m_total ? double(m_done) / double(m_total) : 1.0);
}

void WriteProgress::finish() {
    if (m_done >= m_total) return;
    m_done = m_total;
    reportProgress(m_progress, "writing", 1.0);
}

void NcGroupWriter::writeColumn(int var, const void* data, std::size_t count,
                                std::size_t valueBytes, WriteProgress* progress) const {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t start = 0; start < count; start += kWriteBlock) {
        const std::size_t n = std::min(kWriteBlock, count - start);
        // nc_put_vara writes memory of the variable's own type, so no conversion happens.
        m_group.check(nc_put_vara(id(), var, &start, &n, bytes + start * valueBytes),
                      "cannot write variable " + m_group.varName(var));
        if (progress) progress->advance(n);
    }
}

} // namespace strata::io
