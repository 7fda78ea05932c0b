// Atomic writes: the content arrives whole, an existing file is replaced only on success, and
// no failure (the writer throwing, a missing directory, a failed rename) leaves a file or a
// temporary behind.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "cbfstl/error.hpp"
#include "cbfstl/io/outputs/atomic_file.hpp"

namespace cbfstl::io {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class IoAtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("cbfstl_io_atomic_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  static void put(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }

  fs::path dir_;
};

TEST_F(IoAtomicFile, WritesTheContentAndLeavesNoTemporary) {
  write_file_atomically(dir_ / "a.txt", std::string_view("hello\nworld\n"));
  EXPECT_EQ(read(dir_ / "a.txt"), "hello\nworld\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"a.txt"});
}

TEST_F(IoAtomicFile, StreamsContentLargerThanItsBuffer) {
  // 1 MB of a non-repeating pattern, written in pieces of odd sizes.
  std::string expected;
  for (int i = 0; i < 100000; ++i) expected += std::to_string(i * 7919 % 100003) + ",";
  write_file_atomically(dir_ / "big.csv", [&](std::ostream& out) {
    for (std::size_t at = 0; at < expected.size(); at += 997) {
      out << expected.substr(at, 997);
    }
  });
  EXPECT_EQ(read(dir_ / "big.csv"), expected);
}

TEST_F(IoAtomicFile, ReplacesAnExistingFileOnSuccess) {
  put(dir_ / "s.json", "old content that is longer than the new one");
  write_file_atomically(dir_ / "s.json", std::string_view("new"));
  EXPECT_EQ(read(dir_ / "s.json"), "new");
  EXPECT_EQ(entries(), std::vector<std::string>{"s.json"});
}

TEST_F(IoAtomicFile, AnExceptionFromTheWriterLeavesNoFileAndNoTemporary) {
  // More than the 64 KiB buffer, so part of the content has reached the temporary file.
  const auto writer = [](std::ostream& out) {
    out << std::string(200000, 'x');
    throw std::runtime_error("interrupted");
  };
  try {
    write_file_atomically(dir_ / "trace.csv", writer);
    FAIL() << "expected the writer's exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "interrupted");  // propagated unchanged, not wrapped
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(IoAtomicFile, AnExceptionFromTheWriterKeepsTheExistingFile) {
  put(dir_ / "trace.csv", "previous run");
  EXPECT_THROW(write_file_atomically(dir_ / "trace.csv",
                                     [](std::ostream& out) {
                                       out << "half a row,";
                                       throw Error("stop");
                                     }),
               Error);
  EXPECT_EQ(read(dir_ / "trace.csv"), "previous run");
  EXPECT_EQ(entries(), std::vector<std::string>{"trace.csv"});
}

TEST_F(IoAtomicFile, AMissingDirectoryThrowsNamingThePathAndTheReason) {
  const fs::path path = dir_ / "missing" / "summary.json";
  try {
    write_file_atomically(path, std::string_view("{}"));
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": cannot create temporary file '" +
                                         path.string() + ".tmp." + std::to_string(::getpid()) +
                                         "': " + std::strerror(ENOENT));
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(IoAtomicFile, AFailedRenameRemovesTheTemporary) {
  // A non-empty directory cannot be replaced by a file.
  fs::create_directories(dir_ / "events.json" / "inside");
  try {
    write_file_atomically(dir_ / "events.json", std::string_view("[]"));
    FAIL() << "expected cbfstl::Error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind((dir_ / "events.json").string() + ": cannot rename '", 0), 0u)
        << message;
    EXPECT_NE(message.find(std::strerror(EISDIR)), std::string::npos) << message;
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"events.json"});
  EXPECT_TRUE(fs::is_directory(dir_ / "events.json"));
}

TEST_F(IoAtomicFile, TheUnsyncedNameVariantWritesTheSameWay) {
  put(dir_ / "r.json", "an older record");
  write_file_atomically_unsynced_name(dir_ / "r.json", std::string_view("{\"id\": 1}\n"));
  write_file_atomically_unsynced_name(dir_ / "s.json", std::string_view("{}\n"));
  sync_directory(dir_);
  EXPECT_EQ(read(dir_ / "r.json"), "{\"id\": 1}\n");
  EXPECT_EQ(read(dir_ / "s.json"), "{}\n");
  EXPECT_EQ(entries(), (std::vector<std::string>{"r.json", "s.json"}));
  // Its failures are those of write_file_atomically: nothing left behind.
  EXPECT_THROW(write_file_atomically_unsynced_name(dir_ / "missing" / "t.json", "{}"), Error);
  EXPECT_EQ(entries(), (std::vector<std::string>{"r.json", "s.json"}));
}

TEST(IoAtomicFileName, TheTemporaryIsBesideTheTargetAndNamedByThePid) {
  EXPECT_EQ(temporary_path("out/trace.csv"),
            fs::path("out/trace.csv.tmp." + std::to_string(::getpid())));
}

}  // namespace
}  // namespace cbfstl::io
