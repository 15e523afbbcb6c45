// The CLI's crash guard: while an input is read, SIGSEGV / SIGBUS / SIGFPE end the program with
// one error line naming the command, the file and the library the fault is in, and exit 1.
// Each crash runs in a forked child, so the test binary itself survives.
#include "CrashGuard.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace strata::cli;

namespace {

struct Crash {
    int exitCode = -1; ///< exit status, or 128 + signal if killed
    std::string err;   ///< what the child wrote to stderr
};

/// Run `crash` in a child under a guard for `file`, capturing its stderr.
template <class F> Crash crashInChild(const char* command, const char* file, F crash) {
    int fds[2];
    EXPECT_EQ(::pipe(fds), 0);
    pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        ::dup2(fds[1], STDERR_FILENO);
        setCrashCommand(command);
        ReadCrashGuard guard(file);
        crash();
        ::_exit(0); // not reached when the guard works
    }
    ::close(fds[1]);
    Crash c;
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) c.err.append(buf, std::size_t(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    c.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return c;
}

// A fault inside a shared library: libc's strlen on an unmapped address.
void faultInLibc() {
    const char* volatile bad = reinterpret_cast<const char*>(std::uintptr_t(64));
    std::printf("%zu", std::strlen(bad));
}

// A fault in the program's own code (an unmapped address, not null: a null store is
// undefined behaviour the compiler may delete).
void faultInProgram() {
    volatile int* volatile p = reinterpret_cast<int*>(std::uintptr_t(64));
    *p = 1;
}

} // namespace

TEST(CliCrashGuard, sanitizerBuildsLeaveSignalsToTheSanitizer) {
#if defined(__SANITIZE_ADDRESS__)
    EXPECT_FALSE(crashGuardsActive());
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    EXPECT_FALSE(crashGuardsActive());
#else
    EXPECT_TRUE(crashGuardsActive());
#endif
#else
    EXPECT_TRUE(crashGuardsActive());
#endif
}

TEST(CliCrashGuard, faultInALibraryNamesCommandFileAndLibrary) {
    if (!crashGuardsActive()) GTEST_SKIP() << "sanitizer build: no handlers";
    auto c = crashInChild("info", "/data/model.nc", faultInLibc);
    EXPECT_EQ(c.exitCode, 1) << c.err;
    EXPECT_EQ(c.err, "strata info: error: /data/model.nc: reading failed inside libc.so.6 "
                     "(the file is probably damaged)\n");
}

TEST(CliCrashGuard, everyGuardedSignalExitsOne) {
    if (!crashGuardsActive()) GTEST_SKIP() << "sanitizer build: no handlers";
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE}) {
        auto c = crashInChild("convert", "in.nc", [sig] { ::raise(sig); });
        EXPECT_EQ(c.exitCode, 1) << strsignal(sig) << ": " << c.err;
        EXPECT_EQ(c.err.rfind("strata convert: error: in.nc: reading failed inside ", 0), 0u)
            << c.err;
    }
}

TEST(CliCrashGuard, faultInStrataItselfIsCalledABug) {
    if (!crashGuardsActive()) GTEST_SKIP() << "sanitizer build: no handlers";
    auto c = crashInChild("info", "m.gml", faultInProgram);
    EXPECT_EQ(c.exitCode, 1) << c.err;
    EXPECT_NE(c.err.find("m.gml: reading failed inside strata itself (a bug in Strata"),
              std::string::npos)
        << c.err;
}

TEST(CliCrashGuard, nestedGuardsNameTheInnerFileAndRestoreTheHandlers) {
    if (!crashGuardsActive()) GTEST_SKIP() << "sanitizer build: no handlers";
    auto c = crashInChild("convert", "outer.csv", [] {
        { ReadCrashGuard inner("inner.tif"); }
        faultInLibc(); // back under the outer guard
    });
    EXPECT_NE(c.err.find("error: outer.csv: reading failed"), std::string::npos) << c.err;
    // After the last guard ends, the default action is back: the signal kills the process.
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    pid_t pid = ::fork();
    if (pid == 0) {
        { ReadCrashGuard g("x.nc"); }
        ::raise(SIGFPE);
        ::_exit(0);
    }
    ::close(fds[0]);
    ::close(fds[1]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGFPE);
}

// calc's load reads inside the script library, which installs no handlers: calc passes
// guardedRead as the read scope, and a crash inside it names the loaded file.
TEST(CliCrashGuard, guardedReadNamesItsFileWhileTheReadRuns) {
    if (!crashGuardsActive()) GTEST_SKIP() << "sanitizer build: no handlers";
    auto c = crashInChild("calc", "script.sma",
                          [] { guardedRead("/data/loaded.nc", faultInLibc); });
    EXPECT_EQ(c.exitCode, 1) << c.err;
    EXPECT_EQ(c.err, "strata calc: error: /data/loaded.nc: reading failed inside libc.so.6 "
                     "(the file is probably damaged)\n");
}
