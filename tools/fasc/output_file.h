// Writes a whole file or nothing: the text goes to a temporary name beside the target, which is
// renamed over it only when everything was written (a failed run leaves no partial file).
#pragma once

#include <string>
#include <string_view>

namespace fas::cli {

// Returns an error message, or an empty string when the file was written.
std::string write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace fas::cli
