// The report's figures: drawn by validation/plot_report.py (matplotlib) from
// the series, read back as PNG and embedded as base64 so the page stands alone.
#include <fmt/format.h>

#include "dembench/error.hpp"
#include "dembench/output_file.hpp"
#include "dembench/plotting.hpp"
#include "report_parts.hpp"

namespace dembench::validation {
namespace fs = std::filesystem;

std::string base64_encode(const std::string& bytes) {
  static constexpr char k[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  const auto b = [&](std::size_t j) { return static_cast<unsigned>(static_cast<unsigned char>(bytes[j])); };
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (b(i) << 16) | (b(i + 1) << 8) | b(i + 2);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += k[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = b(i) << 16;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (b(i) << 16) | (b(i + 1) << 8);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

fs::path default_plot_script() { return fs::path(DEMBENCH_VALIDATION_DIR) / "plot_report.py"; }

namespace report_detail {

std::map<std::string, std::string> render_figures(const ReportOptions& opt,
                                                  const nlohmann::json& series,
                                                  const fs::path& work) {
  fs::create_directories(work);
  const fs::path in = work / "series.json";
  // A scratch file in a private temporary folder: no reader can see it half-written.
  write_text_file_atomically(in, series.dump());
  PlotScript plot;
  plot.script = opt.plot_script.empty() ? default_plot_script() : opt.plot_script;
  plot.args = {in.string(), work.string()};
  plot.work_dir = work;
  plot.mpl_config_dir = work / "mpl";
  plot.timeout = std::chrono::seconds(300);
  plot.purpose = "the report's figures";
  plot.alternative = "Or run 'dembench report --no-figures'.";
  run_plot_script(plot);
  std::map<std::string, std::string> out;
  for (const auto& entry : series.at("figures")) {
    const std::string name = entry.get<std::string>();
    const fs::path png = work / (name + ".png");
    if (!fs::exists(png))
      throw Error(fmt::format("The plotting script {} did not write {}.", plot.script.string(),
                              png.string()));
    out[name] = base64_encode(read_file(png));
  }
  // A run's picture that the script could not draw (it says why on stderr)
  // costs that picture only: the page notes it.
  if (series.contains("run_pictures"))
    for (const auto& run : series.at("run_pictures"))
      for (const char* kind : kRunPictureKinds) {
        const std::string name = run.at("name").get<std::string>() + "-" + kind;
        const fs::path png = work / (name + ".png");
        if (fs::exists(png)) out[name] = base64_encode(read_file(png));
      }
  return out;
}

const std::string& figure_caption(const std::string& name) {
  static const std::map<std::string, std::string> c{
      {"fig2a", "Fig. 2a — v̄_s against γ̄ = γ̇ sqrt(d/g); inset: φ against I."},
      {"fig2b", "Fig. 2b — v̄_s against I."},
      {"fig3", "Fig. 3 — v̄_s at fixed I against (ρ̄−1)/sqrt(ρ̄), lines through the origin; "
               "inset: the traditional scaling against ρ̄−1 (log–log) with its power-law fits."},
      {"fig4", "Fig. 4 — traditionally scaled v̄_s/(ρ̄−1) against γ̄."},
      {"fig5a", "Fig. 5a — μ_eff against I with the two-segment fit; inset: z against I with "
                "the two-power-law fit."},
      {"fig5b", "Fig. 5b — v̄_s sqrt(ρ̄)/(ρ̄−1) against I with Eq. 9 (β = 1, solid; fitted β, "
                "dashed); inset: φ against I."},
      {kRigidityFigure,
       "Rigidity series — z(I), φ(I) and μ_eff(I) coloured by κ = (Y*/P)^(2/3), with each κ "
       "group's fits; below, the z breakpoint I_c and μ_eff's saturation I, β (Eq. 9) and "
       "φ(I_c) against κ, with one-standard-error bars."}};
  static const std::string none;
  const auto it = c.find(name);
  return it == c.end() ? none : it->second;
}

std::string figure_html(const std::string& name, const std::string& base64_png) {
  // The rigidity figure has six panels: it gets the page's width.
  return fmt::format(
      "<div class=\"{3}\" id=\"{0}\"><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><br>"
      "<small>{2}</small></div>\n",
      html_escape(name), base64_png, html_escape(figure_caption(name)),
      name == kRigidityFigure ? "fig wide" : "fig");
}

}  // namespace report_detail
}  // namespace dembench::validation
