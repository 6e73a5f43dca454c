#pragma once
// What every fuzz target counts as a finding. A reader may refuse an input with a
// graspling::Error (ConfigError, FormatError, MeshError, ...): that is its job. Anything else
// is a finding: a crash, a sanitizer report or a leak (libFuzzer and the sanitizers report
// those themselves), another exception escaping the library (reported here, then abort), or a
// property of an accepted input that does not hold (check()).

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "graspling/common/errors.hpp"

namespace fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "\n==graspling-fuzz== FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// Calls `fn`; true when it returned, false when it refused the input with a graspling::Error.
template <class F>
bool accepts(F&& fn) {
  try {
    fn();
    return true;
  } catch (const graspling::Error&) {
    return false;
  } catch (const std::exception& e) {
    finding(std::string("a non-graspling exception escaped: ") + typeid(e).name() + ": " +
            e.what());
  } catch (...) {
    finding("a non-std exception escaped");
  }
}

/// A property every accepted input must have.
inline void check(bool holds, const std::string& what) {
  if (!holds) finding(what);
}

}  // namespace fuzz
