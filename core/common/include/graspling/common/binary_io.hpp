#pragma once
/// The little-endian byte format shared by every saved file (networks, buffers, the
/// experiment's checkpoint), and atomic files. Internal to graspling (namespace io): installed
/// because the layers above share it, not an API for users.
///
/// Every such file is: 8-byte magic, u32 format version, a body written with ByteWriter, then a
/// u64 FNV-1a checksum of everything before it. Doubles are stored as their IEEE-754 bit patterns,
/// so a save/load round trip is exact to the bit.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace graspling::io {

/// FNV-1a, 64 bit.
std::uint64_t fnv1a64(std::string_view bytes);

/// Appends little-endian values to a byte string.
class ByteWriter {
 public:
  void bytes(std::string_view b) { out_.append(b); }
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void f64(double v);
  void vector(const Eigen::VectorXd& v);  // values only; the size is the caller's business
  void matrix(const Eigen::MatrixXd& m);  // column-major values only
  /// Appends the checksum of everything written so far and returns the finished bytes.
  std::string finish();
  const std::string& data() const { return out_; }

 private:
  std::string out_;
};

/// Reads little-endian values, throwing FormatError (naming `source`, what was being read and the
/// byte offset) when the data ends early.
class ByteReader {
 public:
  ByteReader(std::string_view data, std::string source) : data_(data), source_(std::move(source)) {}
  /// Checks the magic and the checksum, and returns the version; call first.
  std::uint32_t begin(std::string_view magic, std::string_view what);
  std::string_view bytes(std::size_t n, std::string_view what);
  std::uint8_t u8(std::string_view what);
  std::uint32_t u32(std::string_view what);
  std::uint64_t u64(std::string_view what);
  double f64(std::string_view what);
  void vector(Eigen::VectorXd& v, std::string_view what);  // reads v.size() values
  void matrix(Eigen::MatrixXd& m, std::string_view what);  // reads m.size() values
  /// Refuses trailing bytes after the body (before the checksum).
  void end();
  /// Throws FormatError with this reader's source.
  [[noreturn]] void fail(const std::string& message) const;
  const std::string& source() const { return source_; }

 private:
  void need(std::size_t n, std::string_view what) const;
  std::string_view data_;  // without the trailing checksum once begin() ran
  std::string source_;
  std::size_t pos_ = 0;
};

/// Writes `bytes` to `path` atomically: a temporary file in the same directory, flushed to disk,
/// then renamed over `path`, so an interrupted save leaves any previous file intact.
/// Throws graspling::Error naming the path on failure.
void atomic_write_file(const std::filesystem::path& path, std::string_view bytes);

/// The whole content of `path`; throws FormatError naming the path when it cannot be opened.
std::string read_whole_file(const std::filesystem::path& path);

}  // namespace graspling::io
