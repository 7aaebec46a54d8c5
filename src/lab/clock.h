#pragma once
//! The lab's clock, in milliseconds (in the browser, the page's performance.now()).

#include <chrono>

namespace lab {

inline double nowMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace lab
