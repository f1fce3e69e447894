// Growing outputs: files appended in O(1) per record, and the ParaView
// series whose .pvd index gains one line per frame.
//
// The .pvd holds free space before its closing tags while it grows; a new
// frame's line is written into that space in place, '<' last (rheo/output.hpp
// says why), and frames are renamed into place before they are listed.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "io/output_internal.hpp"
#include "rheo/input_file.hpp"
#include "rheo/output.hpp"

namespace rheo {

AppendFile::AppendFile(AppendFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), size_(other.size_), path_(std::move(other.path_)) {}

AppendFile& AppendFile::operator=(AppendFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    size_ = other.size_;
    path_ = std::move(other.path_);
  }
  return *this;
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

Result<AppendFile> AppendFile::open(const std::string& path, std::optional<std::uint64_t> keep) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (keep ? 0 : O_TRUNC);
  AppendFile f;
  f.path_ = path;
  f.fd_ = ::open(path.c_str(), flags, 0644);
  if (f.fd_ < 0) return Error{io::osError("open", path, errno)};
  struct stat st {};
  if (::fstat(f.fd_, &st) != 0) return Error{io::osError("stat", path, errno)};
  if (!S_ISREG(st.st_mode)) return Error{"cannot append to '" + path + "': not a regular file"};
  if (keep) {
    if (static_cast<std::uint64_t>(st.st_size) < *keep)
      return Error{path + ": " + std::to_string(st.st_size) + " bytes, shorter than the " + std::to_string(*keep) +
                   " bytes recorded in the checkpoint"};
    if (::ftruncate(f.fd_, static_cast<off_t>(*keep)) != 0) return Error{io::osError("truncate", path, errno)};
    f.size_ = *keep;
  }
  return f;
}

Result<AppendFile> AppendFile::start(const std::string& path, std::string_view initial,
                                     std::optional<std::uint64_t> keep) {
  if (!keep) {
    if (auto s = writeFileAtomic(path, std::string(initial)); !s) return s.error();
    keep = initial.size();
  }
  return open(path, keep);
}

Status AppendFile::writeAt(std::uint64_t offset, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::pwrite(fd_, bytes.data() + done, bytes.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Error{io::osError("write", path_, n < 0 ? errno : EIO)};
    done += static_cast<std::size_t>(n);
  }
  size_ = std::max(size_, offset + bytes.size());
  return okStatus();
}

Status AppendFile::append(std::string_view bytes) { return writeAt(size_, bytes); }

namespace {

constexpr std::string_view kPvdHead =
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    "  <Collection>\n";
constexpr std::string_view kPvdTail = "  </Collection>\n</VTKFile>\n";

std::string frameName(std::size_t index, std::string_view extension = "vtu") {
  char file[32];
  std::snprintf(file, sizeof file, "frame_%06zu.", index);
  return file + std::string(extension);
}

}  // namespace

PvdSeries::PvdSeries(std::string directory, const std::string& name, std::optional<Mark> resume)
    : directory_(std::move(directory)),
      indexPath_((std::filesystem::path(directory_) / (name + ".pvd")).string()),
      frames_(resume ? resume->frames : 0),
      resume_(resume) {}

std::string PvdSeries::setAsidePath() const { return indexPath_ + kSetAsideSuffix; }

Status PvdSeries::setAside() {
  std::error_code ec;
  if (!std::filesystem::exists(indexPath_, ec)) return okStatus();  // none, or already set aside by a killed run
  std::filesystem::rename(indexPath_, setAsidePath(), ec);
  if (ec) return Error{io::osError("rename", indexPath_, ec.value())};
  return okStatus();
}

Status PvdSeries::open() {
  if (index_.isOpen()) return okStatus();
  std::error_code ec;
  if (!directory_.empty()) {
    std::filesystem::create_directories(directory_, ec);
    if (ec) return Error{io::osError("create directory", directory_, ec.value())};
  }
  const std::string aside = setAsidePath();
  const bool wasSetAside = std::filesystem::exists(aside, ec);
  listed_ = kPvdHead;
  if (resume_) {  // the lines of the earlier index, wherever it is now
    const std::uint64_t want = resume_->indexBytes;
    if (want < kPvdHead.size() + kPvdTail.size())
      return Error{indexPath_ + ": the checkpoint records an index of " + std::to_string(want) + " bytes"};
    auto earlier = readInputFile(wasSetAside ? aside : indexPath_, "index");
    if (!earlier) return earlier.error();
    if (earlier->size() < want - kPvdTail.size())
      return Error{indexPath_ + ": " + std::to_string(earlier->size()) + " bytes, shorter than the " +
                   std::to_string(want) + " bytes recorded in the checkpoint"};
    listed_ = earlier->substr(0, want - kPvdTail.size());
  }
  if (auto s = rewrite(listed_.size()); !s) return s;
  if (wasSetAside) std::filesystem::remove(aside, ec);
  return okStatus();
}

Status PvdSeries::rewrite(std::size_t free) {
  constexpr std::size_t kMinFree = 4096;
  if (free > 0) free = std::max(free, kMinFree);
  std::string text = listed_;
  if (free > 0) text.append(free - 1, ' ').push_back('\n');
  text += kPvdTail;
  index_ = AppendFile();
  if (auto s = writeFileAtomic(indexPath_, text); !s) return s;
  auto f = AppendFile::open(indexPath_, text.size());
  if (!f) return f.error();
  index_ = std::move(*f);
  return okStatus();
}

Status PvdSeries::finish() {
  if (!index_.isOpen() || index_.size() == listed_.size() + kPvdTail.size()) return okStatus();
  return rewrite(0);
}

PvdSeries::Mark PvdSeries::mark() const { return {frames_, index_.isOpen() ? listed_.size() + kPvdTail.size() : 0}; }

Status PvdSeries::writeFrame(const std::string& vtu) {
  if (auto s = open(); !s) return s;
  return writeFileAtomic((std::filesystem::path(directory_) / frameName(frames_)).string(), vtu);
}

std::string PvdSeries::nextFrameName() const {
  const std::string name = frameName(frames_, "");
  return name.substr(0, name.size() - 1);
}

Status PvdSeries::indexFrame(double time, std::string_view extension) {
  if (auto s = open(); !s) return s;
  const std::string line = "    <DataSet timestep=\"" + io::formatDouble(time) + "\" part=\"0\" file=\"" +
                           frameName(frames_, extension) + "\"/>\n";
  const std::uint64_t at = listed_.size();
  const bool full = at + line.size() + kPvdTail.size() >= index_.size();  // the space's last newline stays
  if (full) {  // a new index with more space
    listed_ += line;
    if (auto s = rewrite(listed_.size()); !s) return s;
  } else {  // into the space, the '<' after the rest: a cut write leaves text, not a broken tag
    const std::size_t open = line.find('<');
    if (auto s = index_.writeAt(at + open + 1, std::string_view(line).substr(open + 1)); !s) return s;
    if (auto s = index_.writeAt(at + open, "<"); !s) return s;
    listed_ += line;
  }
  ++frames_;
  return okStatus();
}

Status PvdSeries::addFrame(double time, const Model& model, const State& state) {
  if (auto s = writeFrame(vtuText(model, state)); !s) return s;
  return indexFrame(time);
}

}  // namespace rheo
