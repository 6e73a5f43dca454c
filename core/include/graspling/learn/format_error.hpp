#pragma once
/// The exception for a checkpoint (network or buffer file) that cannot be read back.

#include <string>
#include <utility>

#include "graspling/physics/errors.hpp"

namespace graspling::learn {

/// A malformed, truncated, corrupted or shape-mismatched checkpoint; `source` names the file (or
/// the in-memory source) and the message says what is wrong and where.
class FormatError : public graspling::Error {
 public:
  /// `source` is the file path or a caller-chosen label; `message` says what is wrong.
  FormatError(std::string source, const std::string& message)
      : Error(source + ": " + message), source_(std::move(source)) {}
  /// The file path or label of the data that failed to load.
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

}  // namespace graspling::learn
