// What the commands tell a user (issue #18, part 5): `dembench --help`
// lists the commands in the order a new user needs them, and progress is a
// live line with an ETA on a terminal but plain lines, one per stage or run,
// in a log.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "dembench/subprocess.hpp"
#include "progress_line.hpp"

namespace cli = dembench::cli;

namespace {

std::vector<std::string> listed_commands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool in_list = false;
  static const std::regex entry(R"(^  ([a-z][a-z-]*)\s)");
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0 || line.rfind("SUBCOMMANDS:", 0) == 0) {
      in_list = true;
      continue;
    }
    std::smatch m;
    if (in_list && std::regex_search(line, m, entry)) names.push_back(m[1].str());
  }
  return names;
}

// Everything `f` writes to a FILE*, as text.
template <typename F>
std::string written_by(F f) {
  std::FILE* out = std::tmpfile();
  f(out);
  std::fflush(out);
  std::rewind(out);
  std::string text;
  for (int c = std::fgetc(out); c != EOF; c = std::fgetc(out)) text.push_back(static_cast<char>(c));
  std::fclose(out);
  return text;
}

void feed(cli::ProgressLine& line) {
  for (int k = 0; k <= 4; ++k) line({"compaction", 0.5 * k, 2.0, 1000.0});
  for (int k = 0; k <= 4; ++k) line({"production", 2.0 + k, 6.0, 1000.0});
  line({"done", 6.0, 6.0, 0.0});
  line.finish();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(CliMessages, HelpListsCommandsInTheOrderANewUserNeedsThem) {
  const auto help = dembench::capture_output({DEMBENCH_EXE, "--help"});
  ASSERT_TRUE(help.has_value());
  const std::vector<std::string> want{"engines", "check-case", "prepare", "run", "extract",
                                      "early-stop", "report", "campaign", "verify", "bench"};
  EXPECT_EQ(listed_commands(*help), want) << *help;
}

TEST(CliMessages, ProgressInALogIsOneLineAsEachStageStartsAndEnds) {
  const std::string text = written_by([](std::FILE* out) {
    cli::ProgressLine line(out, false);
    feed(line);
  });
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(count(text, "\n"), 4u) << text;
  EXPECT_EQ(count(text, "compaction   t = 0 / 2 s   started"), 1u) << text;
  EXPECT_EQ(count(text, "compaction   t = 2 / 2 s   done in"), 1u) << text;
  EXPECT_EQ(count(text, "production   t = 6 / 6 s   done in"), 1u) << text;
  EXPECT_EQ(text.find("done   "), std::string::npos) << text;
}

TEST(CliMessages, ProgressOnATerminalIsOneLiveLineWithAnEta) {
  const std::string text = written_by([](std::FILE* out) {
    cli::ProgressLine line(out, true);
    feed(line);
  });
  EXPECT_EQ(count(text, "\r"), 11u) << text;
  EXPECT_NE(text.find("ETA"), std::string::npos);
  EXPECT_EQ(count(text, "\n"), 3u) << text;  // one as each stage ends
}

TEST(CliMessages, RunCounterGivesOneLinePerRunInALogAndALiveLineOnATerminal) {
  const auto runs = [](std::FILE* out, bool live) {
    cli::RunCounter c("verify", out, live);
    c.set_total(2);
    for (const char* r : {"a", "b"}) {
      c.start(r);
      c.done(std::string(r) + " passed");
    }
  };
  const std::string log = written_by([&](std::FILE* out) { runs(out, false); });
  EXPECT_EQ(log, "verify: [1/2] a passed\nverify: [2/2] b passed\n");
  const std::string tty = written_by([&](std::FILE* out) { runs(out, true); });
  EXPECT_EQ(count(tty, "\r"), 4u) << tty;
  EXPECT_NE(tty.find("verify: [1/2] running b   ETA "), std::string::npos) << tty;
  EXPECT_EQ(count(tty, "\n"), 1u) << tty;
}
