// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Output files that appear whole or not at all: written to a temporary next to the target,
/// flushed to disk, then renamed over it (POSIX rename is atomic within a file system), so a
/// reader, a crash or `kill -9` sees the old file or the complete new one. Only regular files
/// are ever replaced: a device, FIFO, directory or socket at the target is refused, and a
/// symbolic link is followed to the file it names (a dangling link or a link loop is refused),
/// so `--out /dev/full` fails instead of turning the device node into a file.
#pragma once

#include <cstdio>
#include <functional>
#include <ostream>
#include <string>

namespace pliant::io {

/// One atomic write in progress. Write through file() (or stream()), then Commit(); if the
/// object is destroyed without Commit() — an exception, an early return — the temporary is
/// removed and the target is untouched.
class AtomicFile {
 public:
  /// Checks the target and creates the temporary `<target>.tmp-<pid>-<n>`.
  /// @throws FileError naming `path` if the target is not a regular file (see the file
  ///         comment) or the temporary cannot be created.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The temporary, open for binary writing.
  std::FILE* file() const { return file_; }
  /// The same temporary as a std::ostream (buffered; Commit flushes it).
  std::ostream& stream();
  /// The path as given, and the regular file that will be replaced (a symbolic link resolved).
  const std::string& path() const { return path_; }
  const std::string& target() const { return target_; }

  /// Flushes and fsyncs the temporary and renames it over the target.
  /// @throws FileError naming `path` on a write error (e.g. a full disk) or a failed rename;
  ///         the temporary is removed and the target keeps its old content.
  void Commit();

 private:
  class StreamBuffer;
  std::string path_, target_, temporary_;
  std::FILE* file_ = nullptr;
  int slot_ = -1;  // in the signal-cleanup table, or -1
  StreamBuffer* buffer_ = nullptr;
  std::ostream* stream_ = nullptr;
};

/// AtomicFile with `write` filling its stream.
/// @throws FileError as AtomicFile; whatever `write` throws (the target is then untouched).
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Makes SIGINT, SIGTERM and SIGHUP remove every pending AtomicFile temporary of this process
/// before the signal takes its default action (so an interrupted `voxelize` leaves no
/// multi-gigabyte `.tmp-…` behind). Signals whose disposition is not the default (e.g. ignored
/// under nohup) are left alone. Call once, from a program's main; idempotent.
void RemoveTemporariesOnSignal();

}  // namespace pliant::io
