// What a module file must be before dlopen reads it: a whole shared library for this machine. A
// file cut short (a copy interrupted, a disk filled) maps pages past its end, and the loader's
// first read of one stops the process with SIGBUS; a library for another machine fails inside
// the loader with a message that does not say so. Both are found here from the ELF headers.
#pragma once

#include <optional>
#include <string>

namespace fas {

// Why the file at `path` cannot be loaded as a shared library here (a sentence, without the
// path), or nothing when its headers are whole and for this machine.
std::optional<std::string> module_file_problem(const std::string& path);

}  // namespace fas
