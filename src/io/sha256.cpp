/// @file sha256.cpp
#include "io/sha256.hpp"

#include <openssl/evp.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace loci {
namespace {

struct DigestContext {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context{EVP_MD_CTX_new(),
                                                                  &EVP_MD_CTX_free};
  DigestContext() {
    if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("cannot start a SHA-256 digest (OpenSSL)");
  }
  void add(const void* data, std::size_t size) {
    if (EVP_DigestUpdate(context.get(), data, size) != 1)
      throw std::runtime_error("SHA-256 digest failed (OpenSSL)");
  }
  std::string hex() {
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int size = 0;
    if (EVP_DigestFinal_ex(context.get(), digest.data(), &size) != 1)
      throw std::runtime_error("SHA-256 digest failed (OpenSSL)");
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    for (unsigned int k = 0; k < size; ++k) {
      out += kDigits[digest[k] >> 4];
      out += kDigits[digest[k] & 15];
    }
    return out;
  }
};

}  // namespace

std::string sha256Hex(std::string_view bytes) {
  DigestContext d;
  d.add(bytes.data(), bytes.size());
  return d.hex();
}

std::string sha256OfFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read: " + std::strerror(errno));
  DigestContext d;
  std::array<char, 1 << 16> buffer;
  while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0)
    d.add(buffer.data(), static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw std::runtime_error(file.string() + ": read error");
  return d.hex();
}

}  // namespace loci
