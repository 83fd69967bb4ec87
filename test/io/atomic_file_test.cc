// SPDX-License-Identifier: BSD-3-Clause
// io::AtomicFile: the target is replaced whole or not at all, only regular files are replaced
// (devices, FIFOs, directories and unresolvable links are refused), a link is written through,
// and no temporary outlives a failure, an abandoned write or SIGTERM.
#include <pliant/io/atomic_file.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <pliant/io/file_error.h>

#include <support/scratch_dir_test.h>

namespace fs = std::filesystem;

namespace pliant::io {
namespace {

class AtomicFileTest : public test::ScratchDirTest {
 protected:
  AtomicFileTest() : ScratchDirTest("pliant_atomic_file") {}

  static std::string Read(const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  // Files in the folder other than `keep` (temporaries left behind).
  int Others(const std::string& keep) const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += e.path().filename() != keep;
    return n;
  }
  static std::string MessageOf(const std::function<void()>& f) {
    try {
      f();
    } catch (const FileError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(AtomicFileTest, ReplacesARegularFileWhole) {
  const fs::path out = dir_ / "out.txt";
  std::ofstream(out) << "old content that is longer";
  WriteFileAtomically(out.string(), [](std::ostream& o) { o << "new"; });
  EXPECT_EQ(Read(out), "new");
  EXPECT_EQ(Others("out.txt"), 0);
  // Through FILE* as well, and a second write to the same path.
  AtomicFile file(out.string());
  std::fputs("again", file.file());
  EXPECT_EQ(Read(out), "new");  // untouched until Commit
  file.Commit();
  EXPECT_EQ(Read(out), "again");
}

TEST_F(AtomicFileTest, AFailedOrAbandonedWriteLeavesTheTargetAndNoTemporary) {
  const fs::path out = dir_ / "out.txt";
  std::ofstream(out) << "old";
  EXPECT_THROW(WriteFileAtomically(out.string(),
                                   [](std::ostream& o) {
                                     o << "partial";
                                     throw std::runtime_error("writer failed");
                                   }),
               std::runtime_error);
  { AtomicFile abandoned(out.string()); }
  EXPECT_EQ(Read(out), "old");
  EXPECT_EQ(Others("out.txt"), 0);
}

TEST_F(AtomicFileTest, ADeviceIsRefusedNotReplaced) {
  ASSERT_TRUE(fs::exists("/dev/full"));
  const std::string m = MessageOf([] { WriteFileAtomically("/dev/full", [](std::ostream& o) { o << "x"; }); });
  EXPECT_NE(m.find("/dev/full: is a character device; pliant writes only regular files"), std::string::npos) << m;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(AtomicFileTest, FifoDirectoryAndBadLinksAreRefused) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(MessageOf([&] { AtomicFile f(fifo.string()); }).find("is a FIFO"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_NE(MessageOf([&] { AtomicFile f(dir_.string()); }).find("is a directory"), std::string::npos);

  const fs::path loop = dir_ / "loop";
  fs::create_symlink(loop, loop);
  const std::string m = MessageOf([&] { AtomicFile f(loop.string()); });
  EXPECT_NE(m.find("loop: is a symbolic link that does not resolve to a file"), std::string::npos) << m;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(loop)));
  const fs::path dangling = dir_ / "dangling";
  fs::create_symlink(dir_ / "nowhere" / "x", dangling);
  EXPECT_NE(MessageOf([&] { AtomicFile f(dangling.string()); }).find("does not resolve"), std::string::npos);
}

TEST_F(AtomicFileTest, ALinkIsWrittenThroughAndKept) {
  const fs::path file = dir_ / "real.txt", link = dir_ / "link.txt";
  std::ofstream(file) << "old";
  fs::create_symlink(file, link);
  WriteFileAtomically(link.string(), [](std::ostream& o) { o << "new"; });
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(Read(file), "new");
}

TEST_F(AtomicFileTest, AFullDiskIsAnErrorNamingThePath) {
  // /dev/full as the folder is impossible; a write error shows on a closed-for-writing stream
  // instead: a writer that breaks the stream makes Commit fail and leaves no temporary.
  const fs::path out = dir_ / "out.txt";
  const std::string m = MessageOf([&] {
    WriteFileAtomically(out.string(), [](std::ostream& o) { o.setstate(std::ios::badbit); });
  });
  EXPECT_NE(m.find(out.string() + ": error while writing"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Others("out.txt"), 0);
}

TEST_F(AtomicFileTest, SigtermRemovesThePendingTemporary) {
  const fs::path out = dir_ / "big.bin";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RemoveTemporariesOnSignal();
    AtomicFile file(out.string());
    std::fputs("partial", file.file());
    std::fflush(file.file());
    ::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));  // the default action still happens
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Others(""), 0);
}

}  // namespace
}  // namespace pliant::io
