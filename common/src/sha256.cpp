// Case identity: SHA-256 of the case text, through OpenSSL's EVP interface.
#include <openssl/evp.h>

#include <array>
#include <memory>

#include <fmt/format.h>

#include "dembench/case.hpp"
#include "dembench/error.hpp"

namespace dembench {

std::string Case::sha256() const {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1 ||
      EVP_DigestUpdate(ctx.get(), source_text.data(), source_text.size()) != 1 ||
      EVP_DigestFinal_ex(ctx.get(), digest.data(), &length) != 1) {
    throw Error("OpenSSL could not compute the SHA-256 of the case text.");
  }
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

}  // namespace dembench
