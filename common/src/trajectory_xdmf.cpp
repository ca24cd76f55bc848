// The XDMF sidecar (docs/trajectory_schema.md, "ParaView"). XDMF 2 syntax:
// ParaView 5.11's "XDMF Reader" and its Xdmf3 readers both read it (checked
// by verification/paraview/open_trajectory.py under pvbatch), and HyperSlab
// items let every frame's grid select its row of /frames/* without copying.
#include "dembench/trajectory_xdmf.hpp"

#include <fmt/format.h>

namespace dembench {
namespace {

// The file name goes into XML text: a name with & or < must not break it.
std::string xml_escaped(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

struct Column {
  const char* name;
  const char* number_type;
  int precision;
};

// /particles/* (static, N values): the same rows in every frame.
constexpr Column kStatic[] = {
    {"radius", "Float", 8}, {"kind", "Char", 1}, {"material", "Int", 4}, {"id", "Int", 8}};

std::string static_attribute(const std::string& h5, std::size_t n, const Column& c) {
  return fmt::format(
      "        <Attribute Name=\"{0}\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      "          <DataItem Dimensions=\"{1}\" NumberType=\"{2}\" Precision=\"{3}\" "
      "Format=\"HDF\">{4}:/particles/{0}</DataItem>\n"
      "        </Attribute>\n",
      c.name, n, c.number_type, c.precision, h5);
}

// Row `frame` of /frames/NAME (F x N x 3): start, stride and count of the slab.
std::string frame_slab(const std::string& h5, std::size_t frames, std::size_t n, std::size_t frame,
                       const char* name) {
  return fmt::format(
      "<DataItem ItemType=\"HyperSlab\" Dimensions=\"{2} 3\" Type=\"HyperSlab\">\n"
      "            <DataItem Dimensions=\"3 3\" Format=\"XML\">{3} 0 0 1 1 1 1 {2} 3</DataItem>\n"
      "            <DataItem Dimensions=\"{1} {2} 3\" NumberType=\"Float\" Precision=\"8\" "
      "Format=\"HDF\">{0}:/frames/{4}</DataItem>\n"
      "          </DataItem>",
      h5, frames, n, frame, name);
}

std::string frame_grid(const std::string& h5, std::size_t frames, std::size_t n, std::size_t f,
                       double time) {
  std::string g = fmt::format(
      "      <Grid Name=\"frame {0}\" GridType=\"Uniform\">\n"
      "        <Time Value=\"{1}\"/>\n"
      "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{2}\" NodesPerElement=\"1\"/>\n"
      "        <Geometry GeometryType=\"XYZ\">\n"
      "          {3}\n"
      "        </Geometry>\n",
      f, time, n, frame_slab(h5, frames, n, f, "position"));
  for (const auto& c : kStatic) g += static_attribute(h5, n, c);
  for (const char* v : {"velocity", "angular_velocity"})
    g += fmt::format(
        "        <Attribute Name=\"{0}\" AttributeType=\"Vector\" Center=\"Node\">\n"
        "          {1}\n"
        "        </Attribute>\n",
        v, frame_slab(h5, frames, n, f, v));
  g += "      </Grid>\n";
  return g;
}

}  // namespace

std::filesystem::path xdmf_sidecar_path(const std::filesystem::path& trajectory) {
  if (trajectory.extension() == ".xdmf") return trajectory.string() + ".xdmf";
  auto p = trajectory;
  p.replace_extension(".xdmf");
  return p;
}

std::string trajectory_xdmf(const std::string& h5_file_name, std::size_t particles,
                            const std::vector<double>& frame_times) {
  const std::string h5 = xml_escaped(h5_file_name);
  std::string x = fmt::format(
      "<?xml version=\"1.0\" ?>\n"
      "<!-- The particles of the trajectory beside this file, as points: written with it\n"
      "     by dembench, opened by `paraview FILE.xdmf`. Layout: docs/trajectory_schema.md. -->\n"
      "<Xdmf Version=\"2.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  for (std::size_t f = 0; f < frame_times.size(); ++f)
    x += frame_grid(h5, frame_times.size(), particles, f, frame_times[f]);
  x += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x;
}

}  // namespace dembench
