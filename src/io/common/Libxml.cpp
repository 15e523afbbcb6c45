#include "io/common/Libxml.hpp"

#include "strata/util/Error.hpp"

#include <libxml/catalog.h>
#include <libxml/parser.h>
#include <libxml/xmlIO.h>

#include <mutex>
#include <set>
#include <string>

namespace strata::io::xml {

namespace {
thread_local int t_noLoads = 0;

xmlParserInputPtr guardedLoader(const char* url, const char* id, xmlParserCtxtPtr ctxt) {
    if (t_noLoads > 0)
        return nullptr; // libxml2 reports "failed to load external entity"
    return xmlNoNetExternalEntityLoader(url, id, ctxt);
}
} // namespace

NoExternalLoads::NoExternalLoads() { ++t_noLoads; }
NoExternalLoads::~NoExternalLoads() { --t_noLoads; }

void initLibxml() {
    static std::once_flag once;
    std::call_once(once, [] {
        xmlInitParser();
        // Resolves through the catalogs, then refuses http:// and ftp:// (libxml2's own
        // no-network loader), whatever options a later parse passes; refuses everything
        // inside a NoExternalLoads scope.
        xmlSetExternalEntityLoader(guardedLoader);
    });
}

void loadCatalog(const std::filesystem::path& catalog) {
    initLibxml();
    static std::mutex mutex;
    static std::set<std::string> loaded;
    std::lock_guard lock(mutex);
    const std::string key = std::filesystem::absolute(catalog).lexically_normal().string();
    if (loaded.count(key))
        return;
    if (xmlLoadCatalog(key.c_str()) != 0)
        throw IoError(key + ": cannot load the XML catalog");
    loaded.insert(key);
}

} // namespace strata::io::xml
