#include "hipan/core/error.h"

namespace hipan {

void require(bool cond, const std::string& where, const std::string& what) {
  if (!cond) throw Error(where + ": " + what);
}

}  // namespace hipan
