#include "cbfstl/io/outputs/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <streambuf>
#include <string>

#include "cbfstl/error.hpp"

namespace cbfstl::io {
namespace {

std::string reason(int error) { return std::strerror(error); }

// A buffered output stream buffer over a POSIX file descriptor, so the file can be fsync'd
// (std::ofstream gives no access to its descriptor). Keeps the errno of the first failed write.
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  FdBuffer(const FdBuffer&) = delete;
  FdBuffer& operator=(const FdBuffer&) = delete;
  ~FdBuffer() override = default;

  [[nodiscard]] int error() const noexcept { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  int sync() override { return drain() ? 0 : -1; }

 private:
  // Writes out the buffered bytes; false (and error_ set) on failure.
  bool drain() {
    const char* data = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    while (left > 0) {
      const ssize_t n = ::write(fd_, data, left);
      if (n < 0) {
        if (errno == EINTR) continue;
        if (error_ == 0) error_ = errno;
        return false;
      }
      data += n;
      left -= static_cast<std::size_t>(n);
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return true;
  }

  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

// Owns the temporary file until it has been renamed: closes and removes it otherwise.
class TemporaryFile {
 public:
  TemporaryFile(const std::filesystem::path& target, std::filesystem::path path)
      : target_(target), path_(std::move(path)) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) fail("cannot create temporary file '" + path_.string() + "'", errno);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!renamed_) ::unlink(path_.c_str());
  }

  [[nodiscard]] int fd() const noexcept { return fd_; }

  // fsync, close and rename over the target: the content is on disk before it becomes
  // visible under the target's name.
  void commit() {
    if (::fsync(fd_) != 0) fail("cannot sync '" + path_.string() + "'", errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot close '" + path_.string() + "'", errno);
    if (::rename(path_.c_str(), target_.c_str()) != 0) {
      fail("cannot rename '" + path_.string() + "' over it", errno);
    }
    renamed_ = true;
  }

  [[noreturn]] void fail(const std::string& what, int error) const {
    throw Error(target_.string() + ": " + what + ": " + reason(error));
  }

 private:
  std::filesystem::path target_;
  std::filesystem::path path_;
  int fd_ = -1;
  bool renamed_ = false;
};

// The temporary file written, synced and renamed over `path`.
void write_and_rename(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write) {
  TemporaryFile file(path, temporary_path(path));
  FdBuffer buffer(file.fd());
  std::ostream out(&buffer);
  write(out);
  out.flush();
  if (!out || buffer.error() != 0) {
    file.fail("cannot write '" + temporary_path(path).string() + "'",
              buffer.error() != 0 ? buffer.error() : EIO);
  }
  file.commit();
}

std::function<void(std::ostream&)> content_writer(std::string_view content) {
  return [content](std::ostream& out) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  };
}

}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& path) {
  std::filesystem::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());
  return temporary;
}

void sync_directory(const std::filesystem::path& directory) {
  const std::filesystem::path name = directory.empty() ? "." : directory;
  const int fd = ::open(name.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  static_cast<void>(::fsync(fd));
  ::close(fd);
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  write_and_rename(path, write);
  sync_directory(path.parent_path());
}

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  write_file_atomically(path, content_writer(content));
}

void write_file_atomically_unsynced_name(const std::filesystem::path& path,
                                         std::string_view content) {
  write_and_rename(path, content_writer(content));
}

}  // namespace cbfstl::io
