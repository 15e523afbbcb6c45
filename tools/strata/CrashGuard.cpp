#include "CrashGuard.hpp"

#include <link.h>
#include <signal.h>
#include <ucontext.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define STRATA_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) ||                     \
    __has_feature(memory_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define STRATA_SANITIZED 1
#endif
#endif

namespace strata::cli {

namespace {

constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE};

/// Everything the handler reads is prepared here beforehand: it may only read memory and call
/// write(2) and _exit(2) (no allocation, no stdio, no locks: the crash may be inside malloc).
struct CrashState {
    char prefix[2048] = {};   // "strata CMD: error: FILE: reading failed inside "
    std::size_t prefixLength = 0;
    /// Address ranges of the loaded shared objects (snapshot at guard installation).
    struct Object {
        std::uintptr_t begin = 0, end = 0;
        char name[64] = {};
    };
    Object objects[128];
    int objectCount = 0;
    int depth = 0;
    struct sigaction previous[3];
};
CrashState g_state;
std::string g_command = "strata";
std::string g_file;

void buildPrefix() {
    const std::string text = "strata " + g_command + ": error: " + g_file +
                             ": reading failed inside ";
    // A path too long for the buffer is cut: the message stays one line.
    const std::size_t n = std::min(text.size(), sizeof g_state.prefix - 1);
    std::memcpy(g_state.prefix, text.data(), n);
    g_state.prefix[n] = '\0';
    g_state.prefixLength = n;
}

int rememberObject(dl_phdr_info* info, std::size_t, void*) {
    if (g_state.objectCount >= int(std::size(g_state.objects))) return 1;
    auto& o = g_state.objects[g_state.objectCount];
    o.begin = UINTPTR_MAX;
    o.end = 0;
    for (int k = 0; k < info->dlpi_phnum; ++k) {
        const auto& ph = info->dlpi_phdr[k];
        if (ph.p_type != PT_LOAD || !(ph.p_flags & PF_X)) continue; // code only
        o.begin = std::min<std::uintptr_t>(o.begin, info->dlpi_addr + ph.p_vaddr);
        o.end = std::max<std::uintptr_t>(o.end, info->dlpi_addr + ph.p_vaddr + ph.p_memsz);
    }
    if (o.end == 0) return 0;
    // The main program has an empty name: a crash there is in Strata's own code.
    const char* path = info->dlpi_name && *info->dlpi_name ? info->dlpi_name : "";
    const char* base = std::strrchr(path, '/');
    base = base ? base + 1 : path;
    std::strncpy(o.name, base, sizeof o.name - 1);
    ++g_state.objectCount;
    return 0;
}

std::uintptr_t faultingPc(void* context) {
    const auto* uc = static_cast<const ucontext_t*>(context);
#if defined(__x86_64__)
    return std::uintptr_t(uc->uc_mcontext.gregs[REG_RIP]);
#elif defined(__aarch64__)
    return std::uintptr_t(uc->uc_mcontext.pc);
#else
    (void)uc;
    return 0;
#endif
}

void writeAll(const char* text, std::size_t length) {
    while (length > 0) {
        const ssize_t n = ::write(STDERR_FILENO, text, length);
        if (n <= 0) return;
        text += n;
        length -= std::size_t(n);
    }
}

void writeText(const char* text) { writeAll(text, std::strlen(text)); }

extern "C" void onCrash(int, siginfo_t*, void* context) {
    const std::uintptr_t pc = faultingPc(context);
    const char* library = nullptr;
    for (int k = 0; k < g_state.objectCount; ++k)
        if (pc >= g_state.objects[k].begin && pc < g_state.objects[k].end)
            library = g_state.objects[k].name;
    writeAll(g_state.prefix, g_state.prefixLength);
    if (library && *library) {
        writeText(library);
        writeText(" (the file is probably damaged)\n");
    } else if (library) {
        // Strata's own code: a bug to fix, not a damaged file to blame.
        writeText("strata itself (a bug in Strata: please report it with this file)\n");
    } else {
        writeText("a library (the file is probably damaged)\n");
    }
    ::_exit(1);
}

void install() {
    // An alternate stack, so that a stack overflow (deep recursion in a decoder) is caught too.
    static char altStack[64 * 1024];
    stack_t ss{};
    ss.ss_sp = altStack;
    ss.ss_size = sizeof altStack;
    ::sigaltstack(&ss, nullptr);
    g_state.objectCount = 0;
    ::dl_iterate_phdr(rememberObject, nullptr);
    struct sigaction sa {};
    sa.sa_sigaction = onCrash;
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK | SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    for (std::size_t k = 0; k < std::size(kSignals); ++k)
        ::sigaction(kSignals[k], &sa, &g_state.previous[k]);
}

void restore() {
    for (std::size_t k = 0; k < std::size(kSignals); ++k)
        ::sigaction(kSignals[k], &g_state.previous[k], nullptr);
}

} // namespace

void setCrashCommand(const std::string& command) { g_command = command; }

bool crashGuardsActive() {
#ifdef STRATA_SANITIZED
    return false;
#else
    return true;
#endif
}

ReadCrashGuard::ReadCrashGuard(const std::filesystem::path& file) : m_previousFile(g_file) {
    if (!crashGuardsActive()) return;
    g_file = file.string();
    buildPrefix();
    if (g_state.depth++ == 0) install();
}

ReadCrashGuard::~ReadCrashGuard() {
    if (!crashGuardsActive()) return;
    g_file = m_previousFile;
    buildPrefix();
    if (--g_state.depth == 0) restore();
}

void guardedRead(const std::filesystem::path& file, const std::function<void()>& read) {
    ReadCrashGuard guard(file);
    read();
}

} // namespace strata::cli
