// Case identity: SHA-256 of the case text, through OpenSSL's EVP interface.
#include <openssl/evp.h>

#include <array>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "dembench/case.hpp"
#include "dembench/error.hpp"

namespace dembench {

namespace {

std::string sha256_hex(const std::string& text) {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1 ||
      EVP_DigestUpdate(ctx.get(), text.data(), text.size()) != 1 ||
      EVP_DigestFinal_ex(ctx.get(), digest.data(), &length) != 1) {
    throw Error("OpenSSL could not compute the SHA-256 of the case text.");
  }
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

}  // namespace

std::string Case::sha256() const { return sha256_hex(source_text); }

std::string Case::conditions_sha256() const {
  toml::table t;
  try {
    t = toml::parse(source_text);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("The text of case '{}' is not TOML ({}); it has no conditions hash.", name,
                            e.description()));
  }
  if (auto* c = t["case"].as_table()) {
    c->erase("name");
    c->erase("description");
  }
  if (auto* c = t["contact"].as_table()) c->erase("law");
  // toml++ keeps a table's keys sorted: the text no longer depends on their order.
  std::ostringstream text;
  text << t;
  return sha256_hex(text.str());
}

}  // namespace dembench
