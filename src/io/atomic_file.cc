// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of atomic_file.h.
#include <pliant/io/atomic_file.h>

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <streambuf>
#include <system_error>

#include <pliant/io/file_error.h>

namespace fs = std::filesystem;

namespace pliant::io {
namespace {

std::string Errno() { return std::strerror(errno); }

// Temporaries the signal handler removes. A slot is claimed (kClaiming), filled, then published
// (kActive); the handler reads only published slots and calls only unlink(), which is
// async-signal-safe. Paths longer than PATH_MAX are not registered (nothing to clean up then).
enum SlotState : int { kFree = 0, kClaiming = 1, kActive = 2 };
constexpr int kSlots = 16;
struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX] = {};
};
std::array<Slot, kSlots> g_slots;

int Register(const std::string& temporary) {
  if (temporary.size() >= PATH_MAX) return -1;
  for (int k = 0; k < kSlots; ++k) {
    int expected = kFree;
    if (!g_slots[k].state.compare_exchange_strong(expected, kClaiming)) continue;
    std::memcpy(g_slots[k].path, temporary.c_str(), temporary.size() + 1);
    g_slots[k].state.store(kActive);
    return k;
  }
  return -1;  // more than kSlots writes at once: the extra ones are not cleaned up on a signal
}

void Unregister(int slot) {
  if (slot >= 0) g_slots[slot].state.store(kFree);
}

extern "C" void RemoveTemporariesAndReraise(int signal_number) {
  for (Slot& s : g_slots)
    if (s.state.load() == kActive) ::unlink(s.path);
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

// The regular file `path` names (a symbolic link followed), which may not exist yet.
std::string ResolveTarget(const std::string& path) {
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (ec && link.type() != fs::file_type::not_found)
    throw FileError(path, "cannot inspect the output path: " + ec.message());
  fs::path target = path;
  fs::file_status status = link;
  if (fs::is_symlink(link)) {
    target = fs::canonical(path, ec);  // ELOOP for a loop, ENOENT for a dangling link
    if (ec) throw FileError(path, "is a symbolic link that does not resolve to a file (" + ec.message() + ")");
    status = fs::status(target, ec);
  }
  if (!fs::exists(status) || fs::is_regular_file(status)) return target.string();
  const char* kind = fs::is_directory(status)       ? "a directory"
                     : fs::is_character_file(status) ? "a character device"
                     : fs::is_block_file(status)     ? "a block device"
                     : fs::is_fifo(status)           ? "a FIFO"
                     : fs::is_socket(status)         ? "a socket"
                                                     : "not a regular file";
  throw FileError(path, std::string("is ") + kind + "; pliant writes only regular files (it replaces the file " +
                            "whole, which would replace the " + (kind[0] == 'a' ? kind + 2 : kind) + " itself)");
}

std::string TemporaryFor(const std::string& target) {
  static std::atomic<unsigned> counter{0};
  return target + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" + std::to_string(counter++);
}

}  // namespace

// A write-only streambuf over the temporary's FILE* (stdio does the buffering).
class AtomicFile::StreamBuffer final : public std::streambuf {
 public:
  explicit StreamBuffer(std::FILE* f) : file_(f) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    return std::fputc(c, file_) == EOF ? traits_type::eof() : c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    return static_cast<std::streamsize>(std::fwrite(s, 1, static_cast<std::size_t>(n), file_));
  }
  int sync() override { return std::fflush(file_) == 0 ? 0 : -1; }

 private:
  std::FILE* file_;
};

AtomicFile::AtomicFile(const std::string& path) : path_(path), target_(ResolveTarget(path)) {
  temporary_ = TemporaryFor(target_);
  slot_ = Register(temporary_);  // before the file exists, so a signal cannot miss it
  file_ = std::fopen(temporary_.c_str(), "wbx");
  if (file_ == nullptr) {
    const std::string reason = Errno();
    Unregister(slot_);
    throw FileError(path_, "cannot create the temporary file '" + temporary_ + "': " + reason);
  }
}

AtomicFile::~AtomicFile() {
  delete stream_;
  delete buffer_;
  if (file_ != nullptr) {
    std::fclose(file_);
    ::unlink(temporary_.c_str());
  }
  Unregister(slot_);
}

std::ostream& AtomicFile::stream() {
  if (stream_ == nullptr) {
    buffer_ = new StreamBuffer(file_);
    stream_ = new std::ostream(buffer_);
  }
  return *stream_;
}

void AtomicFile::Commit() {
  PLIANT_THROW_UNLESS(file_ != nullptr, "AtomicFile: " << path_ << " was already committed");
  const auto fail = [&](const std::string& what) {
    std::fclose(file_);
    file_ = nullptr;
    ::unlink(temporary_.c_str());
    throw FileError(path_, what);
  };
  if (stream_ != nullptr && !stream_->flush()) fail("error while writing (" + Errno() + ")");
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) fail("error while writing (" + Errno() + ")");
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    ::unlink(temporary_.c_str());
    throw FileError(path_, "error while closing the temporary file (" + Errno() + ")");
  }
  file_ = nullptr;
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const std::string reason = Errno();
    ::unlink(temporary_.c_str());
    throw FileError(path_, "cannot move the temporary file '" + temporary_ + "' here: " + reason);
  }
}

void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path);
  write(file.stream());
  file.Commit();
}

void RemoveTemporariesOnSignal() {
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(signal_number, nullptr, &old) != 0) continue;
    if (old.sa_handler != SIG_DFL || (old.sa_flags & SA_SIGINFO) != 0) continue;  // someone else's, or ignored
    struct sigaction action {};
    action.sa_handler = RemoveTemporariesAndReraise;
    sigemptyset(&action.sa_mask);
    ::sigaction(signal_number, &action, nullptr);
  }
}

}  // namespace pliant::io
