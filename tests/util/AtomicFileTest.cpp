// AtomicFile's clean-up of temporaries left by killed writers: only temporaries of the same
// target whose process is gone are removed; live writers' and unrelated files stay.
#include "strata/util/AtomicFile.hpp"

#include "support/TempDir.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

using namespace strata;
using strata::test::TempDir;
using strata::test::writeFile;

namespace {
/// The id of a process that has exited and been reaped (so kill(pid, 0) gives ESRCH).
long deadPid() {
    pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}
} // namespace

TEST(AtomicFileTest, temporaryOwnerParsesOnlyExactTemporaryNames) {
    std::filesystem::path target = "/x/model.nc";
    EXPECT_EQ(AtomicFile::temporaryOwner(target, ".model.nc.tmp1234_0"), 1234);
    EXPECT_EQ(AtomicFile::temporaryOwner(target, ".model.nc.tmp77_12"), 77);
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, "model.nc"));
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, ".model.nc.tmp"));
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, ".model.nc.tmp12"));
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, ".model.nc.tmp12_"));
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, ".model.nc.tmp12_3x"));
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, ".model.nc.tmpab_3"));
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, ".model.nc.tmp0_3"));
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, ".other.nc.tmp12_3"));
    EXPECT_FALSE(AtomicFile::temporaryOwner(target, ".model.nc.tmp.tmp12_3"));
}

TEST(AtomicFileTest, temporaryNameCarriesTheProcessId) {
    TempDir dir("atomic");
    AtomicFile f(dir / "out.gml");
    EXPECT_EQ(AtomicFile::temporaryOwner(dir / "out.gml", f.tempPath().filename().string()),
              static_cast<long>(::getpid()));
    EXPECT_EQ(f.tempPath().parent_path(), dir.path());
}

TEST(AtomicFileTest, nextWriteRemovesTemporariesOfDeadWritersOnly) {
    TempDir dir("atomic");
    auto target = dir / "model.nc";
    writeFile(target, "old");
    long dead = deadPid();
    auto name = [&](const std::string& file, long pid) {
        return dir / ("." + file + ".tmp" + std::to_string(pid) + "_0");
    };
    auto staleA = name("model.nc", dead);
    auto staleB = dir / (".model.nc.tmp" + std::to_string(dead) + "_17");
    auto live = name("model.nc", static_cast<long>(::getppid())); // our parent still runs
    auto mine = name("model.nc", static_cast<long>(::getpid()));  // this process may still write
    auto otherTarget = name("other.nc", dead);                     // another target's business
    auto unrelated = dir / ".model.nc.tmp-notes";
    for (const auto& p : {staleA, staleB, live, mine, otherTarget, unrelated}) writeFile(p, "x");

    {
        AtomicFile f(target);
        writeFile(f.tempPath(), "new");
        f.commit();
    }
    EXPECT_FALSE(std::filesystem::exists(staleA));
    EXPECT_FALSE(std::filesystem::exists(staleB));
    EXPECT_TRUE(std::filesystem::exists(live));
    EXPECT_TRUE(std::filesystem::exists(mine));
    EXPECT_TRUE(std::filesystem::exists(otherTarget));
    EXPECT_TRUE(std::filesystem::exists(unrelated));
    EXPECT_EQ(strata::test::readFile(target), "new");
}

TEST(AtomicFileTest, uncommittedTemporaryIsRemovedAndTargetKept) {
    TempDir dir("atomic");
    auto target = dir / "a.vtu";
    writeFile(target, "old");
    std::filesystem::path temp;
    {
        AtomicFile f(target);
        temp = f.tempPath();
        writeFile(temp, "half");
    }
    EXPECT_FALSE(std::filesystem::exists(temp));
    EXPECT_EQ(strata::test::readFile(target), "old");
}
