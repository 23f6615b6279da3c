#include "elf_check.h"

#include <elf.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

namespace saferpath::detail {
namespace {

#if UINTPTR_MAX == 0xffffffffffffffffu
using Ehdr = Elf64_Ehdr;
using Phdr = Elf64_Phdr;
constexpr unsigned char kClass = ELFCLASS64;
#else
using Ehdr = Elf32_Ehdr;
using Phdr = Elf32_Phdr;
constexpr unsigned char kClass = ELFCLASS32;
#endif

#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr unsigned char kData = ELFDATA2LSB;
#else
constexpr unsigned char kData = ELFDATA2MSB;
#endif

#if defined(__x86_64__)
constexpr std::uint16_t kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr std::uint16_t kMachine = EM_AARCH64;
#elif defined(__i386__)
constexpr std::uint16_t kMachine = EM_386;
#else
constexpr std::uint16_t kMachine = EM_NONE;  // not checked
#endif

std::string bytes(std::uint64_t n) { return std::to_string(n) + " bytes"; }

}  // namespace

std::string elf_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return "cannot open the file";
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  Ehdr h{};
  if (size < sizeof(Ehdr) || !in.read(reinterpret_cast<char*>(&h), sizeof(Ehdr)))
    return "not an ELF shared library: " + bytes(size) + ", shorter than an ELF header";
  if (std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0) return "not an ELF shared library (no ELF magic number)";
  if (h.e_ident[EI_CLASS] != kClass)
    return std::string("an ELF library of the other word size (") + (h.e_ident[EI_CLASS] == ELFCLASS64 ? "64" : "32") +
           "-bit) than this process";
  if (h.e_ident[EI_DATA] != kData) return "an ELF library of the other byte order than this process";
  if (h.e_type != ET_DYN) return "an ELF file that is not a shared library (e_type " + std::to_string(h.e_type) + ")";
  if (kMachine != EM_NONE && h.e_machine != kMachine)
    return "an ELF library for another machine (e_machine " + std::to_string(h.e_machine) + ")";
  if (h.e_phentsize != sizeof(Phdr) || h.e_phnum == 0)
    return "a malformed ELF library (program header size " + std::to_string(h.e_phentsize) + ", count " +
           std::to_string(h.e_phnum) + ")";
  const std::uint64_t ph_end = static_cast<std::uint64_t>(h.e_phoff) + std::uint64_t{h.e_phnum} * h.e_phentsize;
  if (ph_end > size) return "truncated: " + bytes(size) + ", its program headers end at byte " + std::to_string(ph_end);
  std::vector<Phdr> segments(h.e_phnum);
  in.seekg(static_cast<std::streamoff>(h.e_phoff));
  if (!in.read(reinterpret_cast<char*>(segments.data()), static_cast<std::streamsize>(ph_end - h.e_phoff)))
    return "cannot read the program headers";
  std::uint64_t needed = 0;
  for (const Phdr& p : segments)
    if (p.p_type == PT_LOAD || p.p_type == PT_DYNAMIC)
      needed = std::max<std::uint64_t>(needed, static_cast<std::uint64_t>(p.p_offset) + p.p_filesz);
  if (needed > size) return "truncated: " + bytes(size) + ", its loadable segments need " + bytes(needed);
  if (h.e_shoff != 0) {
    const std::uint64_t sh_end = static_cast<std::uint64_t>(h.e_shoff) + std::uint64_t{h.e_shnum} * h.e_shentsize;
    if (sh_end > size) return "truncated: " + bytes(size) + ", its section headers end at byte " + std::to_string(sh_end);
  }
  return "";
}

}  // namespace saferpath::detail
