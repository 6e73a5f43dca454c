#include "graspling/common/binary_io.hpp"

#include <atomic>
#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "graspling/common/errors.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#define GRASPLING_POSIX_FILES 1
#endif

namespace graspling::io {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

void ByteWriter::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void ByteWriter::u64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xffu));
}

void ByteWriter::f64(double v) {
  u64(std::bit_cast<std::uint64_t>(v));
}

void ByteWriter::vector(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) f64(v[i]);
}

void ByteWriter::matrix(const Eigen::MatrixXd& m) {
  for (Eigen::Index i = 0; i < m.size(); ++i) f64(m.data()[i]);
}

std::string ByteWriter::finish() {
  const std::uint64_t sum = fnv1a64(out_);
  u64(sum);
  return std::move(out_);
}

void ByteReader::fail(const std::string& message) const {
  throw FormatError(source_, message);
}

void ByteReader::need(std::size_t n, std::string_view what) const {
  if (data_.size() - pos_ < n) {
    std::ostringstream msg;
    msg << "truncated file: reading " << what << " needs " << n << " bytes at offset " << pos_
        << " but the data is only " << data_.size() << " bytes long";
    fail(msg.str());
  }
}

std::uint32_t ByteReader::begin(std::string_view magic, std::string_view what) {
  if (data_.size() < magic.size() || data_.substr(0, magic.size()) != magic) {
    std::ostringstream msg;
    msg << "not a " << what << " file (its first " << magic.size()
        << " bytes are not the magic number";
    if (data_.empty()) msg << "; the file is empty";
    msg << ")";
    fail(msg.str());
  }
  pos_ = magic.size();
  return u32("the format version");
}

std::string_view ByteReader::bytes(std::size_t n, std::string_view what) {
  need(n, what);
  const auto b = data_.substr(pos_, n);
  pos_ += n;
  return b;
}

std::uint8_t ByteReader::u8(std::string_view what) {
  need(1, what);
  return static_cast<std::uint8_t>(data_[pos_++]);
}

std::uint32_t ByteReader::u32(std::string_view what) {
  need(4, what);
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(data_[pos_ + i])) << (8 * i);
  pos_ += 4;
  return v;
}

std::uint64_t ByteReader::u64(std::string_view what) {
  need(8, what);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(data_[pos_ + i])) << (8 * i);
  pos_ += 8;
  return v;
}

double ByteReader::f64(std::string_view what) {
  return std::bit_cast<double>(u64(what));
}

void ByteReader::vector(Eigen::VectorXd& v, std::string_view what) {
  need(8 * static_cast<std::size_t>(v.size()), what);
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = f64(what);
}

void ByteReader::matrix(Eigen::MatrixXd& m, std::string_view what) {
  need(8 * static_cast<std::size_t>(m.size()), what);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = f64(what);
}

void ByteReader::end() {
  const std::size_t body_end = pos_;
  const std::uint64_t stored = u64("the checksum at the end of the file");
  if (pos_ != data_.size()) {
    std::ostringstream msg;
    msg << (data_.size() - pos_) << " unexpected trailing bytes after the checksum at offset "
        << body_end;
    fail(msg.str());
  }
  if (stored != fnv1a64(data_.substr(0, body_end)))
    fail(
        "checksum mismatch: the file is corrupted (its content does not match the checksum "
        "stored at its end)");
}

namespace {

std::string errno_text(int err) {
  return std::generic_category().message(err);
}

std::filesystem::path temp_path_for(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::ostringstream name;
  name << path.filename().string() << ".tmp";
#ifdef GRASPLING_POSIX_FILES
  name << "." << static_cast<long>(::getpid());
#endif
  name << "." << counter.fetch_add(1);
  return path.parent_path() / name.str();
}

}  // namespace

void atomic_write_file(const std::filesystem::path& path, std::string_view bytes) {
  if (path.filename().empty())
    throw graspling::Error("cannot save to '" + path.string() + "': the path names no file");
  const std::filesystem::path tmp = temp_path_for(path);
  const auto fail = [&](const std::string& what) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw graspling::Error("cannot save '" + path.string() + "': " + what);
  };
#ifdef GRASPLING_POSIX_FILES
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create temporary file '" + tmp.string() + "': " + errno_text(errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ::ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail("writing '" + tmp.string() + "' failed: " + errno_text(err));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("flushing '" + tmp.string() + "' to disk failed: " + errno_text(err));
  }
  if (::close(fd) != 0) fail("closing '" + tmp.string() + "' failed: " + errno_text(errno));
#else
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail("cannot create temporary file '" + tmp.string() + "'");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) fail("writing '" + tmp.string() + "' failed");
  }
#endif
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) fail("renaming '" + tmp.string() + "' over it failed: " + ec.message());
#ifdef GRASPLING_POSIX_FILES
  // Make the rename itself durable; failure here does not undo a completed save.
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
#endif
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FormatError(path.string(), "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path.string(), "cannot open the file for reading");
  try {
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw FormatError(path.string(), "reading the file failed");
    return data;
  } catch (const std::ios_base::failure& e) {  // libstdc++'s filebuf throws on a read error
    throw FormatError(path.string(), std::string("reading the file failed: ") + e.what());
  }
}

}  // namespace graspling::io
