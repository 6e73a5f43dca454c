#pragma once
/// Exceptions thrown at the API entry for user and configuration errors, for every layer. The
/// per-step hot path never throws: it reports engine trouble through physics::StepStatus.

#include <stdexcept>
#include <string>
#include <utility>

namespace graspling {

/// Base of every graspling exception.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A configuration or description value out of its allowed range; `field` names it.
class ConfigError : public Error {
 public:
  ConfigError(std::string field, const std::string& message)
      : Error(field + ": " + message), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// A handle whose object was removed, or that belongs to no object in this world.
class StaleIdError : public Error {
 public:
  using Error::Error;
};

/// A backend name that this build does not have, or a plugin that does not load.
class BackendError : public Error {
 public:
  using Error::Error;
};

/// A World used by a second thread while another thread is inside one of its functions: a
/// world belongs to one thread at a time (docs/backends.md, "Threads").
class ConcurrentUseError : public Error {
 public:
  using Error::Error;
};

/// A feature the chosen backend does not support (see Capabilities).
class UnsupportedError : public Error {
 public:
  using Error::Error;
};

/// A malformed, truncated, corrupted or shape-mismatched saved file (a network, a buffer, a
/// checkpoint); `source` names the file (or the in-memory source) and the message says what is
/// wrong and where.
class FormatError : public Error {
 public:
  /// `source` is the file path or a caller-chosen label; `message` says what is wrong.
  FormatError(std::string source, const std::string& message)
      : Error(source + ": " + message), source_(std::move(source)) {}
  /// The file path or label of the data that failed to load.
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

}  // namespace graspling
