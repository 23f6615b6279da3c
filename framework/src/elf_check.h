#pragma once
// A check of a shared library's ELF headers against its file size, before dlopen: dlopen maps
// the segments the headers describe, and a truncated file then faults (SIGBUS) inside the
// loader instead of failing (internal to the plugin registry).

#include <string>

namespace saferpath::detail {

// Empty when `path` is a regular file holding an ELF shared object of this process's class
// (32/64-bit), byte order and machine whose program headers, loadable segments and section
// headers lie inside the file; otherwise what is wrong, e.g. "truncated: 409600 bytes, its
// loadable segments need 4194304". Reads the headers only.
std::string elf_problem(const std::string& path);

}  // namespace saferpath::detail
