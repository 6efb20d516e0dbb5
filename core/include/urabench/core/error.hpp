#pragma once
// The one exception type urabench throws for bad input: a message that names the file or field
// and what was expected, meant to be printed to the user as it is.
#include <stdexcept>
#include <string>

namespace urabench::core {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace urabench::core
