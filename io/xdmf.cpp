#include "io/xdmf.h"

#include <charconv>
#include <filesystem>

#include "io/atomic_file.h"

namespace gs {

namespace {

std::string escape_xml(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number_attributes(XdmfNumber number) {
  switch (number) {
    case XdmfNumber::kFloat32:
      return "NumberType=\"Float\" Precision=\"4\"";
    case XdmfNumber::kFloat64:
      return "NumberType=\"Float\" Precision=\"8\"";
    case XdmfNumber::kUInt32:
      return "NumberType=\"UInt\" Precision=\"4\"";
  }
  return "";
}

std::string shortest(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string data_item(const std::string& h5_name, const std::string& dataset, int count,
                      int components, XdmfNumber number) {
  std::string dimensions = std::to_string(count);
  if (components != 1) {
    dimensions += ' ';
    dimensions += std::to_string(components);
  }
  return "<DataItem Dimensions=\"" + dimensions + "\" " + number_attributes(number) +
         " Format=\"HDF\">" + escape_xml(h5_name + ":" + dataset) + "</DataItem>";
}

std::string data_item(const std::string& h5_name, const XdmfFrame& frame, const XdmfField& field) {
  return data_item(h5_name, frame.group + "/" + field.name, frame.count, field.components,
                   field.number);
}

}  // namespace

std::string xdmf_connectivity_dataset(int count) {
  return "/polyvertex/" + std::to_string(count);
}

std::string xdmf_path(const std::string& dump_path) {
  return std::filesystem::path(dump_path).replace_extension(".xdmf").string();
}

std::string xdmf_document(const std::string& h5_name, const std::vector<XdmfFrame>& frames) {
  std::string xml =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<Xdmf Version=\"3.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"glasssim\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfFrame& frame : frames) {
    const std::string n = std::to_string(frame.count);
    xml += "      <Grid Name=\"" + escape_xml(frame.group) + "\" GridType=\"Uniform\">\n";
    xml += "        <Time Value=\"" + shortest(frame.time) + "\"/>\n";
    xml += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
           "\" NodesPerElement=\"1\">\n          " +
           data_item(h5_name, xdmf_connectivity_dataset(frame.count), frame.count, 1,
                     XdmfNumber::kUInt32) +
           "\n        </Topology>\n";
    for (const XdmfField& field : frame.fields) {
      if (field.name != "position") continue;
      xml += "        <Geometry GeometryType=\"XYZ\">\n          " +
             data_item(h5_name, frame, field) + "\n        </Geometry>\n";
    }
    for (const XdmfField& field : frame.fields) {
      if (field.name == "position") continue;
      xml += "        <Attribute Name=\"" + escape_xml(field.name) + "\" AttributeType=\"" +
             (field.components == 3 ? "Vector" : "Scalar") + "\" Center=\"Node\">\n          " +
             data_item(h5_name, frame, field) + "\n        </Attribute>\n";
    }
    xml += "      </Grid>\n";
  }
  xml +=
      "    </Grid>\n"
      "  </Domain>\n"
      "</Xdmf>\n";
  return xml;
}

void write_xdmf(const std::string& dump_path, const std::vector<XdmfFrame>& frames) {
  const std::string h5_name = std::filesystem::path(dump_path).filename().string();
  write_file_atomically(xdmf_path(dump_path), xdmf_document(h5_name, frames));
}

}  // namespace gs
