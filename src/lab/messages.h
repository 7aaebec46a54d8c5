#pragma once
//! The panel's error and warning lines, and the one way work that may run out of memory reports it.

#include <new>
#include <string>

namespace lab {

//! The panel's error and warning lines.
struct Messages {
  std::string error, warning;
  //! Runs `work`; out of memory, says "not enough memory WHAT" and returns false.
  template <class F>
  bool unlessOutOfMemory(const char* what, F&& work) {
    try {
      work();
      return true;
    } catch (const std::bad_alloc&) {
      error = std::string("not enough memory ") + what;
      return false;
    }
  }
};

}  // namespace lab
