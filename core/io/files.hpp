// Reading input files whole, and writing outputs crash-safely: to a temporary file in the same
// folder, then renamed over the destination, so a reader never sees a partial file.
#pragma once
#include <string>

namespace aeos {

/// Whole file as text. Throws InputError naming the path when it cannot be read.
std::string read_text_file(const std::string& path);

/// Writes content to path through a temporary sibling and rename(2). Throws OutputError naming the
/// path on any failure, after removing the temporary file.
void write_file_atomic(const std::string& path, const std::string& content);

/// Throws OutputError naming path ("cannot write (...)", as write_file_atomic would) unless a file
/// can be created beside it. For commands that write only after long work (`aeos train`), so a
/// read-only or missing folder is reported before the work, not after it.
void check_writable(const std::string& path);

}  // namespace aeos
