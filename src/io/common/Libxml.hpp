#pragma once
// Private to io (io/gml and the BRO XML reader of io/borehole): process-wide libxml2 set-up.
// libxml2 keeps its entity loader and catalogs in global state, so they are set once here and
// never changed: the loader refuses every network URL (after catalog resolution), so nothing
// Strata parses or validates can reach out.

#include <filesystem>

namespace strata::io::xml {

/// Initialise libxml2 and install the no-network entity loader (idempotent, thread-safe).
void initLibxml();

/// While an instance lives on this thread, libxml2 loads no external entity, DTD or schema
/// at all (not even local files): used around every parse of an input document.
class NoExternalLoads {
  public:
    NoExternalLoads();
    ~NoExternalLoads();
    NoExternalLoads(const NoExternalLoads&) = delete;
    NoExternalLoads& operator=(const NoExternalLoads&) = delete;
};

/// Add an OASIS catalog to libxml2's default catalog once per path (thread-safe); throws
/// IoError if it cannot be loaded.
void loadCatalog(const std::filesystem::path& catalog);

} // namespace strata::io::xml
