#include "saferpath/ipopt_lock.h"

namespace saferpath {

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace saferpath
