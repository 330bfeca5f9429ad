#include "arcverify/bundle/archive.hpp"

#include <archive.h>
#include <archive_entry.h>
#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "arcverify/solver/problem.hpp"

namespace arcverify::bundle {
namespace {

namespace fs = std::filesystem;

using Writer = std::unique_ptr<struct archive, decltype(&archive_write_free)>;
using Reader = std::unique_ptr<struct archive, decltype(&archive_read_free)>;
using Entry = std::unique_ptr<struct archive_entry, decltype(&archive_entry_free)>;

void check_write(struct archive* a, int status, const std::string& out) {
  if (status < ARCHIVE_OK) {
    throw std::runtime_error(fmt::format("cannot write {}: {}", out, archive_error_string(a)));
  }
}

void add_file(struct archive* a, const std::string& path, const std::string& name, long long mtime,
              const std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot be read");
  const auto size = fs::file_size(path);
  Entry entry(archive_entry_new(), &archive_entry_free);
  archive_entry_set_pathname(entry.get(), name.c_str());
  archive_entry_set_filetype(entry.get(), AE_IFREG);
  archive_entry_set_perm(entry.get(), 0644);
  archive_entry_set_size(entry.get(), static_cast<la_int64_t>(size));
  archive_entry_set_mtime(entry.get(), static_cast<time_t>(mtime), 0);
  check_write(a, archive_write_header(a, entry.get()), out);
  std::array<char, 1 << 16> buffer{};
  while (in) {
    in.read(buffer.data(), buffer.size());
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got > 0 && archive_write_data(a, buffer.data(), got) != static_cast<la_ssize_t>(got)) {
      throw std::runtime_error(fmt::format("cannot write {}: {}", out, archive_error_string(a)));
    }
  }
}

void add_directory(struct archive* a, const std::string& name, long long mtime,
                   const std::string& out) {
  Entry entry(archive_entry_new(), &archive_entry_free);
  archive_entry_set_pathname(entry.get(), (name + "/").c_str());
  archive_entry_set_filetype(entry.get(), AE_IFDIR);
  archive_entry_set_perm(entry.get(), 0755);
  archive_entry_set_mtime(entry.get(), static_cast<time_t>(mtime), 0);
  check_write(a, archive_write_header(a, entry.get()), out);
}

// A member's path, refused unless it is relative, under one top directory, without `..`.
std::string top_of(const std::string& name, const std::string& archive) {
  const fs::path p(name);
  bool dotdot = false;
  for (const auto& part : p) dotdot = dotdot || part == "..";
  if (name.empty() || p.is_absolute() || dotdot) {
    throw InvalidInput(
        fmt::format("{}: member '{}' has a path outside the archive", archive, name));
  }
  return p.begin()->string();
}

void extract_data(struct archive* a, const fs::path& to, const std::string& archive) {
  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + to.string());
  const void* block = nullptr;
  std::size_t size = 0;
  la_int64_t offset = 0;
  int status = ARCHIVE_OK;
  while ((status = archive_read_data_block(a, &block, &size, &offset)) == ARCHIVE_OK) {
    out.seekp(static_cast<std::streamoff>(offset));
    out.write(static_cast<const char*>(block), static_cast<std::streamsize>(size));
  }
  if (status != ARCHIVE_EOF) {
    throw InvalidInput(fmt::format("{}: {}", archive, archive_error_string(a)));
  }
  out.close();
  if (!out) throw std::runtime_error("cannot write " + to.string());
}

}  // namespace

void write_tar_gz(const std::string& top, const std::vector<ArchiveMember>& members,
                  long long mtime, const std::string& out) {
  const std::string temporary = out + ".tmp";
  try {
    Writer a(archive_write_new(), &archive_write_free);
    check_write(a.get(), archive_write_set_format_pax_restricted(a.get()), out);
    check_write(a.get(), archive_write_add_filter_gzip(a.get()), out);
    check_write(a.get(), archive_write_set_filter_option(a.get(), "gzip", "timestamp", nullptr),
                out);
    check_write(a.get(), archive_write_open_filename(a.get(), temporary.c_str()), out);
    add_directory(a.get(), top, mtime, out);
    for (const auto& m : members) add_file(a.get(), m.source, top + "/" + m.name, mtime, out);
    check_write(a.get(), archive_write_close(a.get()), out);
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  std::error_code error;
  fs::rename(temporary, out, error);
  if (error) {
    std::remove(temporary.c_str());
    throw std::runtime_error(fmt::format("cannot write {}: {}", out, error.message()));
  }
}

std::string extract_tar_gz(const std::string& archive, const std::string& dest) {
  Reader a(archive_read_new(), &archive_read_free);
  archive_read_support_filter_gzip(a.get());
  archive_read_support_format_tar(a.get());
  if (archive_read_open_filename(a.get(), archive.c_str(), 1 << 16) != ARCHIVE_OK) {
    throw InvalidInput(fmt::format("{}: {}", archive, archive_error_string(a.get())));
  }
  std::string top;
  struct archive_entry* entry = nullptr;
  int status = ARCHIVE_OK;
  while ((status = archive_read_next_header(a.get(), &entry)) == ARCHIVE_OK) {
    const std::string name = archive_entry_pathname(entry);
    const std::string this_top = top_of(name, archive);
    if (!top.empty() && this_top != top) {
      throw InvalidInput(
          fmt::format("{}: holds {} and {}: a bundle is one directory", archive, top, this_top));
    }
    top = this_top;
    const fs::path to = fs::path(dest) / name;
    const auto type = archive_entry_filetype(entry);
    if (type == AE_IFDIR) {
      fs::create_directories(to);
    } else if (type == AE_IFREG) {
      fs::create_directories(to.parent_path());
      extract_data(a.get(), to, archive);
    } else {
      throw InvalidInput(fmt::format("{}: member '{}' is not a regular file", archive, name));
    }
  }
  if (status != ARCHIVE_EOF) {
    throw InvalidInput(
        fmt::format("{}: not a tar.gz bundle: {}", archive, archive_error_string(a.get())));
  }
  if (top.empty()) throw InvalidInput(archive + ": an empty archive, not a bundle");
  return top;
}

}  // namespace arcverify::bundle
