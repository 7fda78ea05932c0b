#pragma once
/// \file
/// Writing an output file so that readers only ever see the old content or the complete new
/// content: the content goes to a temporary file `NAME.tmp.<pid>` in the same directory, which
/// is flushed, fsync'd and renamed over NAME (rename is atomic within one file system); then
/// the directory is fsync'd, so that the new name survives a power loss too. An interrupted
/// run therefore never leaves a half-written trace.csv or summary.json.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>

namespace cbfstl::io {

/// Writes `path` atomically with the content `write` puts into the stream it is given. On any
/// failure the temporary file is removed and `path` is left as it was: an exception thrown by
/// `write` propagates unchanged; an I/O error (cannot create, write, sync or rename) throws
/// cbfstl::Error naming the path and the system's reason, e.g.
/// `out/trace.csv: cannot create temporary file 'out/trace.csv.tmp.42': No such file or
/// directory`. A new file gets the usual 0666 & ~umask permissions.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

/// The same for content already in memory.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// The same without the directory's fsync: the content is on disk before the name appears,
/// so the file is never half-written, even after a power loss, but until the caller's
/// sync_directory the new name itself may not survive one (a process killed in between loses
/// nothing). For many small files in one directory, where the directory's fsync per file
/// costs as much as the file's own (`cbfstl batch`'s episode records).
void write_file_atomically_unsynced_name(const std::filesystem::path& path,
                                         std::string_view content);

/// fsync of a directory: makes the renames into it durable. Best effort (some file systems
/// cannot sync a directory; the renames are done either way).
void sync_directory(const std::filesystem::path& directory);

/// The temporary file write_file_atomically(path, ...) uses in this process.
[[nodiscard]] std::filesystem::path temporary_path(const std::filesystem::path& path);

}  // namespace cbfstl::io
