// The XDMF sidecar: well-formed XML that references every frame group of the dump with the right
// particle counts, number types and attribute names, rewritten (atomically) after every frame.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "io/dump_hdf5.h"
#include "io/xdmf.h"
#include "tests/io/scratch_dir.h"

namespace gs {
namespace {

namespace fs = std::filesystem;

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<std::unique_ptr<Element>> children;
  std::string text;

  std::vector<const Element*> all(const std::string& child) const {
    std::vector<const Element*> found;
    for (const auto& c : children)
      if (c->name == child) found.push_back(c.get());
    return found;
  }
  const Element& one(const std::string& child) const {
    const auto found = all(child);
    if (found.size() != 1) throw std::runtime_error(name + " has no single <" + child + ">");
    return *found[0];
  }
};

// Just enough XML for the sidecar: a prolog, nested elements with double-quoted attributes, text,
// self-closing tags. Throws on anything malformed (mismatched or unclosed tags, stray characters).
class XmlParser {
 public:
  explicit XmlParser(std::string text) : s_(std::move(text)) {}

  std::unique_ptr<Element> document() {
    skip_space();
    if (s_.compare(i_, 5, "<?xml") == 0) i_ = s_.find("?>", i_) + 2;
    skip_space();
    auto root = element();
    skip_space();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error("XML: " + what + " at offset " + std::to_string(i_));
  }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
      ++i_;
    if (i_ == start) fail("expected a name");
    return s_.substr(start, i_ - start);
  }
  void expect(char c) {
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  std::unique_ptr<Element> element() {
    auto e = std::make_unique<Element>();
    expect('<');
    e->name = name();
    for (skip_space(); i_ < s_.size() && s_[i_] != '>' && s_[i_] != '/'; skip_space()) {
      const std::string key = name();
      expect('=');
      expect('"');
      const std::size_t end = s_.find('"', i_);
      if (end == std::string::npos) fail("unterminated attribute");
      if (!e->attributes.emplace(key, s_.substr(i_, end - i_)).second) fail("repeated attribute");
      i_ = end + 1;
    }
    if (i_ < s_.size() && s_[i_] == '/') {
      ++i_;
      expect('>');
      return e;
    }
    expect('>');
    while (true) {
      const std::size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) fail("unclosed <" + e->name + ">");
      e->text += s_.substr(i_, lt - i_);
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) break;
      e->children.push_back(element());
    }
    i_ += 2;
    if (name() != e->name) fail("mismatched </...> for <" + e->name + ">");
    expect('>');
    const std::size_t first = e->text.find_first_not_of(" \n");
    e->text = first == std::string::npos
                  ? ""
                  : e->text.substr(first, e->text.find_last_not_of(" \n") - first + 1);
    return e;
  }

  std::string s_;
  std::size_t i_ = 0;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Snapshot snapshot(int n, double time) {
  Snapshot s;
  s.time = time;
  s.count = n;
  s.fields.push_back({"position", "m", 3, true, std::vector<float>(3 * n, 0.5f), {}, {}});
  s.fields.push_back({"velocity", "m/s", 3, true, {}, std::vector<double>(3 * n, 0.0), {}});
  s.fields.push_back({"temperature", "degC", 1, true, std::vector<float>(n, 1500.0f), {}, {}});
  s.fields.push_back({"flags", "1", 1, true, {}, {}, std::vector<std::uint32_t>(n, 1)});
  s.tool_state = {1.0};
  return s;
}

TEST(DumpXdmf, SidecarPathReplacesTheExtension) {
  EXPECT_EQ(xdmf_path("out/run.h5"), "out/run.xdmf");
  EXPECT_EQ(xdmf_path("run"), "run.xdmf");
}

TEST(DumpXdmf, ReferencesEveryFrameWithCountsAndAttributes) {
  const Scratch dir("xdmf-frames");
  const std::string path = (dir / "run.h5").string();
  const std::vector<std::pair<int, double>> frames = {{8, 0.0}, {8, 0.125}, {5, 0.25}};
  DumpWriter writer(path, "", "0.1.0");
  EXPECT_EQ(
      XmlParser(read_text(dir / "run.xdmf")).document()->one("Domain").one("Grid").children.size(),
      0u);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    writer.write_frame(snapshot(frames[f].first, frames[f].second));
    const auto xdmf = XmlParser(read_text(dir / "run.xdmf")).document();
    EXPECT_EQ(xdmf->name, "Xdmf");
    EXPECT_EQ(xdmf->attributes.at("Version"), "3.0");
    const Element& series = xdmf->one("Domain").one("Grid");
    EXPECT_EQ(series.attributes.at("GridType"), "Collection");
    EXPECT_EQ(series.attributes.at("CollectionType"), "Temporal");
    ASSERT_EQ(series.all("Grid").size(), f + 1) << "after frame " << f;
  }
  writer.close();

  const auto xdmf = XmlParser(read_text(dir / "run.xdmf")).document();
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const auto grids = xdmf->one("Domain").one("Grid").all("Grid");
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Element& grid = *grids[f];
    const std::string n = std::to_string(frames[f].first);
    char group[32];
    std::snprintf(group, sizeof(group), "/frames/%06zu", f);
    EXPECT_EQ(std::stod(grid.one("Time").attributes.at("Value")), frames[f].second);
    const Element& topology = grid.one("Topology");
    EXPECT_EQ(topology.attributes.at("TopologyType"), "Polyvertex");
    EXPECT_EQ(topology.attributes.at("NumberOfElements"), n);
    // ParaView's Xdmf3 readers and meshio need the vertex list: 0..n-1, stored once per count.
    const Element& vertices = topology.one("DataItem");
    EXPECT_EQ(vertices.text, "run.h5:/polyvertex/" + n);
    EXPECT_EQ(vertices.attributes.at("Dimensions"), n);
    EXPECT_EQ(vertices.attributes.at("NumberType") + vertices.attributes.at("Precision"), "UInt4");
    std::vector<std::uint32_t> ids(static_cast<std::size_t>(frames[f].first), 99);
    const hid_t list = H5Dopen2(file, ("/polyvertex/" + n).c_str(), H5P_DEFAULT);
    ASSERT_GE(list, 0);
    H5Dread(list, H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data());
    H5Dclose(list);
    for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(ids[i], i) << "vertex " << i;
    const Element& geometry = grid.one("Geometry").one("DataItem");
    EXPECT_EQ(grid.one("Geometry").attributes.at("GeometryType"), "XYZ");
    EXPECT_EQ(geometry.text, std::string("run.h5:") + group + "/position");
    EXPECT_EQ(geometry.attributes.at("Dimensions"), n + " 3");
    EXPECT_EQ(geometry.attributes.at("Precision"), "4");

    std::vector<std::string> names, dims, types;
    for (const Element* attribute : grid.all("Attribute")) {
      const Element& item = attribute->one("DataItem");
      names.push_back(attribute->attributes.at("Name"));
      dims.push_back(item.attributes.at("Dimensions"));
      types.push_back(item.attributes.at("NumberType") + item.attributes.at("Precision"));
      EXPECT_EQ(item.attributes.at("Format"), "HDF");
      EXPECT_EQ(item.text, std::string("run.h5:") + group + "/" + names.back());
      const std::string dataset = item.text.substr(item.text.find(':') + 1);
      EXPECT_GT(H5Lexists(file, dataset.c_str(), H5P_DEFAULT), 0) << dataset;
    }
    EXPECT_EQ(names, (std::vector<std::string>{"velocity", "temperature", "flags"}));
    EXPECT_EQ(dims, (std::vector<std::string>{n + " 3", n, n}));
    EXPECT_EQ(types, (std::vector<std::string>{"Float8", "Float4", "UInt4"}));
  }
  H5Fclose(file);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_TRUE(entry.path().filename() == "run.h5" || entry.path().filename() == "run.xdmf")
        << "left behind: " << entry.path();
}

TEST(DumpXdmf, AppendKeepsTheEarlierFramesInTheSidecar) {
  const Scratch dir("xdmf-append");
  const std::string path = (dir / "run.h5").string();
  DumpWriter(path, "", "0.1.0").write_frame(snapshot(4, 0.0));
  DumpWriter::append(path).write_frame(snapshot(4, 1.0));
  const auto xdmf = XmlParser(read_text(dir / "run.xdmf")).document();
  const auto grids = xdmf->one("Domain").one("Grid").all("Grid");
  ASSERT_EQ(grids.size(), 2u);
  EXPECT_EQ(grids[0]->one("Geometry").one("DataItem").text, "run.h5:/frames/000000/position");
  EXPECT_EQ(grids[1]->one("Geometry").one("DataItem").text, "run.h5:/frames/000001/position");
}

TEST(DumpXdmf, NamesAreEscaped) {
  XdmfFrame frame{"/frames/000000",
                  0.5,
                  2,
                  {{"position", 3, XdmfNumber::kFloat32}, {"a<b&\"c\"", 1, XdmfNumber::kFloat64}}};
  const std::string xml = xdmf_document("x&y.h5", {frame});
  EXPECT_NE(xml.find("Name=\"a&lt;b&amp;&quot;c&quot;\""), std::string::npos) << xml;
  EXPECT_NE(xml.find(">x&amp;y.h5:/frames/000000/position<"), std::string::npos) << xml;
  EXPECT_EQ(XmlParser(xml).document()->name, "Xdmf");
}

}  // namespace
}  // namespace gs
