#pragma once
// tar.gz archives of one directory (libarchive): written the same byte for byte for the same
// files (owner 0, mode 0644, the time given, no gzip timestamp), read with regular files only.
#include <string>
#include <vector>

namespace arcverify::bundle {

struct ArchiveMember {
  std::string source;  // the file to pack
  std::string name;    // its path under the top directory
};

// Writes OUT as a tar.gz holding TOP/ and TOP/NAME for each member, in the order given, every
// entry stamped with `mtime` (seconds since 1970). Written to a temporary file beside OUT and
// renamed to OUT: OUT is whole or absent. Throws InvalidInput when a file cannot be read,
// std::runtime_error when OUT cannot be written.
void write_tar_gz(const std::string& top, const std::vector<ArchiveMember>& members,
                  long long mtime, const std::string& out);

// Extracts ARCHIVE into DEST (an existing, empty directory) and returns the one top directory
// every entry lies under. Throws InvalidInput naming the archive for anything but a tar.gz of
// regular files and directories under one top directory with relative paths (no `..`, no
// links, devices or absolute paths).
std::string extract_tar_gz(const std::string& archive, const std::string& dest);

}  // namespace arcverify::bundle
