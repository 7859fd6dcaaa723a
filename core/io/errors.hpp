// Typed errors raised at the edges of the core and caught at the application boundary.
#pragma once
#include <stdexcept>
#include <string>

namespace aeos {

/// Input from outside (a file, a flag, a parameter) is wrong. The message is a full sentence that
/// names the file, the key and the problem; the CLI prints it and exits with code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An output could not be written (unwritable folder, full disk). Nothing partial is left behind.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace aeos
