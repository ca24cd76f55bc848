// Issue #17: no string of a case or campaign file reaches an engine's
// command language or a shell unchecked. Every string field is given each
// hostile value (line breaks, form feeds, command substitutions, quotes, the
// characters LIGGGHTS and shells interpret, the empty string) and must be
// refused with an issue naming its key.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "dembench/campaign.hpp"
#include "dembench/case.hpp"
#include "dembench/error.hpp"

namespace fs = std::filesystem;
using namespace dembench;

namespace {

const std::vector<std::string> kHostile = {
    "x\nshell\ftouch\fPWNED\n#", "a\nb", "a\fb", "a\rb", "a\tb", "$(touch PWNED)", "`touch PWNED`",
    "a'b",  "a\"b", "a&b", "a#b", "a b", "a;b", "${x}", "a/b", "..", "-x", ".x", "", std::string(101, 'a')};

bool is_control_free(const std::string& s) {
  for (char ch : s)
    if (static_cast<unsigned char>(ch) < 0x20) return false;
  return true;
}

// A TOML basic string holding exactly `s`.
std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) out += fmt::format("\\u{:04x}", static_cast<unsigned>(ch));
    else out += ch;
  }
  return out + "\"";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

const std::string kShear = R"([case]
name = "ok"
kind = "shear"
description = "a shear case"
[materials.acetate]
density = 1300.0
youngs_modulus = 2.9e9
poisson_ratio = 0.43
friction = 0.3
[materials.steel]
density = 7900.0
youngs_modulus = 193e9
poisson_ratio = 0.29
friction = 0.3
[particles]
bed = "acetate"
intruder = "steel"
wall = "acetate"
[driving]
top_velocity = 1.0
pressure = 78.0
boundary = "constant_pressure"
[gravity]
mode = "modified"
)";

const std::string kCollision = R"([case]
name = "ok"
kind = "collision"
[materials.glass]
density = 2800.0
youngs_modulus = 48e9
poisson_ratio = 0.20
friction = 0.3
[collision]
geometry = "sphere_wall"
[collision.a]
material = "glass"
radius = 0.01
speed = 1.0
[collision.wall]
material = "glass"
radius = 10.0
)";

// Every key whose value a hostile string replaces, and the text that does it.
struct Field {
  std::string key;
  std::function<std::string(const std::string& literal)> text;
  std::function<std::string(const std::string& value)> issue_key = nullptr;  // default: key
};

Field in(const std::string& base, const std::string& key, const std::string& line_start) {
  const std::string old_line = base.substr(base.find(line_start), base.find('\n', base.find(line_start)) -
                                                                      base.find(line_start));
  return {key, [=](const std::string& lit) { return replace(base, old_line, line_start + lit); }};
}

std::vector<Field> case_fields() {
  std::vector<Field> f = {
      in(kShear, "case.name", "name = "),
      in(kShear, "case.kind", "kind = "),
      in(kShear, "particles.bed", "bed = "),
      in(kShear, "particles.intruder", "intruder = "),
      in(kShear, "particles.wall", "wall = "),
      in(kShear, "driving.boundary", "boundary = "),
      in(kShear, "gravity.mode", "mode = "),
      in(kCollision, "case.name", "name = "),
      in(kCollision, "collision.geometry", "geometry = "),
      in(kCollision, "collision.a.material", "material = "),
      {"collision.wall.material",
       [](const std::string& lit) {
         return replace(kCollision, "material = \"glass\"\nradius = 10.0", "material = " + lit + "\nradius = 10.0");
       }},
  };
  // A material's name is a table key: [materials."..."], used by the intruder.
  f.push_back({"materials.", [](const std::string& lit) {
                 return replace(replace(kShear, "[materials.steel]", "[materials." + lit + "]"),
                                "intruder = \"steel\"", "intruder = " + lit);
               },
               [](const std::string& v) { return "materials." + v; }});
  return f;
}

// The keys of the issues `text` raises; empty when it parses.
std::vector<std::string> refused_keys(const std::function<void()>& load) {
  try {
    load();
  } catch (const CaseError& e) {
    std::vector<std::string> keys;
    for (const auto& i : e.issues()) keys.push_back(i.key);
    return keys;
  }
  return {};
}

void expect_refused(const std::vector<std::string>& keys, const std::string& key, const std::string& value) {
  EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end())
      << "key '" << key << "' given " << toml_string(value) << ": no issue names it ("
      << (keys.empty() ? std::string("accepted") : fmt::format("issues name {}", fmt::join(keys, ", "))) << ")";
}

}  // namespace

TEST(HostileStrings, TheTemplatesAreValidCases) {
  EXPECT_NO_THROW((void)parse_case(kShear, "shear.toml"));
  EXPECT_NO_THROW((void)parse_case(kCollision, "collision.toml"));
}

TEST(HostileStrings, EveryCaseStringFieldRefusesEveryHostileValue) {
  for (const auto& field : case_fields())
    for (const auto& v : kHostile) {
      const auto keys = refused_keys([&] { (void)parse_case(field.text(toml_string(v)), "hostile.toml"); });
      expect_refused(keys, field.issue_key ? field.issue_key(v) : field.key, v);
    }
}

TEST(HostileStrings, TheDescriptionStaysFreeTextOnOneLine) {
  const Field d = in(kShear, "case.description", "description = ");
  for (const auto& v : kHostile) {
    const std::string text = d.text(toml_string(v));
    if (is_control_free(v) && v.size() <= 1000) {
      EXPECT_NO_THROW((void)parse_case(text, "described.toml")) << toml_string(v);
    } else {
      expect_refused(refused_keys([&] { (void)parse_case(text, "described.toml"); }), d.key, v);
    }
  }
}

TEST(HostileStrings, TheSafeNameRuleAndTheEmittersGuard) {
  for (const auto& good : {"shear_quick", "shear_paper-pressure-053", "Test1.glass", "_x", "9"}) {
    EXPECT_EQ(name_problem(good), "") << good;
    EXPECT_NO_THROW(require_safe_name("A name", good));
  }
  EXPECT_EQ(name_problem(std::string(kMaxNameLength, 'a')), "");
  for (const auto& v : kHostile) {
    EXPECT_NE(name_problem(v), "") << toml_string(v);
    EXPECT_THROW(require_safe_name("A name", v), EngineError) << toml_string(v);
  }
  EXPECT_EQ(printable("a\nb\fc"), "a\\x0ab\\x0cc");
}

namespace {

struct CampaignDir {
  fs::path dir;
  CampaignDir() : dir(fs::temp_directory_path() / fmt::format("dembench_hostile_campaign_{}", ::getpid())) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(fs::path(DEMBENCH_SOURCE_DIR) / "cases/shear_quick.toml", dir / "base.toml");
  }
  ~CampaignDir() { fs::remove_all(dir); }
  [[nodiscard]] fs::path write(const std::string& text) const {
    std::ofstream(dir / "c.toml") << text;
    return dir / "c.toml";
  }
};

const std::string kCampaign = R"([campaign]
name = @name@
description = @description@
base = @base@
[[sweep]]
name = @sweep@
engines = [@engine@]
[sweep.vary]
@key@ = [1.0, 2.0]
)";

// The campaign with placeholder `slot` given `literal` and every other its valid value.
std::string campaign_text(const std::string& slot, const std::string& literal) {
  const std::vector<std::pair<std::string, std::string>> valid = {
      {"name", "\"camp\""},      {"description", "\"a campaign\""}, {"base", "\"base.toml\""},
      {"sweep", "\"s\""},        {"engine", "\"reference\""},      {"key", "\"driving.top_velocity\""}};
  std::string text = kCampaign;
  for (const auto& [name, value] : valid) text = replace(text, "@" + name + "@", name == slot ? literal : value);
  return text;
}

}  // namespace

TEST(HostileStrings, EveryCampaignStringFieldRefusesEveryHostileValue) {
  const CampaignDir d;
  ASSERT_NO_THROW((void)load_campaign(d.write(campaign_text("", ""))));
  const std::vector<std::pair<std::string, std::string>> fields = {
      {"name", "campaign.name"}, {"base", "campaign.base"},     {"sweep", "sweep[0].name"},
      {"engine", "sweep.s.engines"}, {"key", "sweep.s.vary"}};
  for (const auto& [slot, key] : fields)
    for (const auto& v : kHostile) {
      const fs::path file = d.write(campaign_text(slot, toml_string(v)));
      const auto keys = refused_keys([&] { (void)load_campaign(file); });
      // A well-formed key that is no case key ("-x") is refused by the job's case as unknown.
      const bool named_as_itself = slot == "key" && std::find(keys.begin(), keys.end(), v) != keys.end();
      if (!named_as_itself) expect_refused(keys, key, v);
    }
}

TEST(HostileStrings, TheCampaignDescriptionStaysFreeTextOnOneLine) {
  const CampaignDir d;
  for (const auto& v : kHostile) {
    const fs::path file = d.write(campaign_text("description", toml_string(v)));
    if (is_control_free(v) && v.size() <= 1000) {
      EXPECT_NO_THROW((void)load_campaign(file)) << toml_string(v);
    } else {
      expect_refused(refused_keys([&] { (void)load_campaign(file); }), "campaign.description", v);
    }
  }
}

// 2000 x 1000 jobs took over a minute to expand before the limit; the count
// is now refused before any job is built (kMaxCampaignJobs).
TEST(HostileStrings, ACampaignPastTheJobLimitIsRefusedWithItsCount) {
  const CampaignDir d;
  std::string seeds, speeds;
  for (int i = 0; i < 2000; ++i) seeds += fmt::format("{}{}", i == 0 ? "" : ", ", i + 1);
  for (int i = 0; i < 1000; ++i) speeds += fmt::format("{}{}.0", i == 0 ? "" : ", ", i + 1);
  const std::string text = fmt::format(
      "[campaign]\nname = \"huge\"\nbase = \"base.toml\"\n[[sweep]]\nname = \"s\"\n[sweep.vary]\n"
      "\"protocol.seed\" = [{}]\n\"driving.top_velocity\" = [{}]\n", seeds, speeds);
  try {
    (void)load_campaign(d.write(text));
    FAIL() << "a campaign of 2000000 jobs was expanded";
  } catch (const CaseError& e) {
    ASSERT_EQ(e.issues().size(), 1u) << e.what();
    EXPECT_EQ(e.issues()[0].key, "sweep");
    EXPECT_NE(std::string(e.what()).find("2000000 jobs, more than the 10000"), std::string::npos) << e.what();
  }
}
