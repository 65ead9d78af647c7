#include "io/dump_hdf5.h"

#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/dump_checks.h"
#include "io/dump_space.h"

namespace gs {

namespace {

constexpr const char* kFormat = "glasssim-dump";
constexpr long long kFormatVersion = 1;
constexpr const char* kUnits =
    "SI: m, s, kg, Pa, J; temperatures in degC; each dataset carries its own 'unit' attribute";

// HDF5's exit-time teardown flushes files still open, and crashes on one whose write failed
// part-way (DumpWriter leaves such a file unclosed). It must be switched off before the library
// starts.
[[maybe_unused]] const herr_t kNoExitTeardown = H5dont_atexit();

// An HDF5 call failed; the public functions below turn it into RunError or InputError with context.
struct Hdf5Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// HDF5 prints its error stack to stderr by default; ours goes into the exception instead.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

// The innermost message of the HDF5 error stack: where the failure was detected (it carries the OS
// reason for file errors).
std::string hdf5_reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* error, void* out) -> herr_t {
        auto* text = static_cast<std::string*>(out);
        if (text->empty() && error->desc) *text = error->desc;
        return 0;
      },
      &reason);
  H5Eclear2(H5E_DEFAULT);
  // A failed write says "file write failed: time = ..., errno = 28, error message = 'No space
  // left on device', buf = ...": keep the OS message.
  const std::size_t os = reason.find("error message = '");
  if (os != std::string::npos) {
    const std::size_t from = os + 17;
    reason = "file write failed: " + reason.substr(from, reason.find('\'', from) - from);
  }
  return reason.empty() ? "unknown HDF5 error" : reason;
}

hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw Hdf5Failure(what + ": " + hdf5_reason());
  return id;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Hdf5Failure(what + ": " + hdf5_reason());
}

class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what)
      : id_(check_id(id, what)), close_(close) {}
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

Handle string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "string type");
  return type;
}

Handle scalar_space() {
  return Handle(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
}

// Writes a scalar attribute, creating it or overwriting the existing one.
void write_attribute(hid_t object, const char* name, hid_t type, const void* value) {
  const std::string what = std::string("attribute '") + name + "'";
  const htri_t exists = H5Aexists(object, name);
  check(exists, what);
  Handle attribute(
      exists ? H5Aopen(object, name, H5P_DEFAULT)
             : H5Acreate2(object, name, type, scalar_space().get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose, what);
  check(H5Awrite(attribute.get(), type, value), what);
}

void write_string(hid_t object, const char* name, const std::string& value) {
  const char* text = value.c_str();
  write_attribute(object, name, string_type().get(), &text);
}

void write_int(hid_t object, const char* name, long long value) {
  write_attribute(object, name, H5T_NATIVE_LLONG, &value);
}

void write_double(hid_t object, const char* name, double value) {
  write_attribute(object, name, H5T_NATIVE_DOUBLE, &value);
}

std::string read_string(hid_t object, const char* name) {
  const std::string what = std::string("attribute '") + name + "'";
  Handle attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, what);
  Handle stored(H5Aget_type(attribute.get()), H5Tclose, what);
  if (H5Tget_class(stored.get()) != H5T_STRING || H5Tis_variable_str(stored.get()) <= 0)
    throw Hdf5Failure(what + " is not a variable-length string");
  char* text = nullptr;
  check(H5Aread(attribute.get(), string_type().get(), &text), what);
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

template <typename T>
T read_number(hid_t object, const char* name, hid_t memory_type) {
  const std::string what = std::string("attribute '") + name + "'";
  Handle attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, what);
  T value = 0;
  check(H5Aread(attribute.get(), memory_type, &value), what);
  return value;
}

long long read_int(hid_t object, const char* name) {
  return read_number<long long>(object, name, H5T_NATIVE_LLONG);
}

double read_double(hid_t object, const char* name) {
  return read_number<double>(object, name, H5T_NATIVE_DOUBLE);
}

std::string frame_group(int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "/frames/%06d", frame);
  return name;
}

// Metadata stays in memory until the per-frame flush, so a kill mid-frame leaves the file as of the
// last flush instead of with half-updated group indexes. No file lock: HDF5's lock would keep
// every reader (ParaView, h5py, `glasssim render`) out until the run ends, and a reader's lock
// would fail the run; readers see the file as of the last flush (docs/dump-format.md).
Handle file_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access list");
  check(H5Pset_file_locking(fapl.get(), false, true), "file locking");
  H5AC_cache_config_t config;
  config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  check(H5Pget_mdc_config(fapl.get(), &config), "metadata cache");
  config.evictions_enabled = false;
  config.incr_mode = H5C_incr__off;
  config.flash_incr_mode = H5C_flash_incr__off;
  config.decr_mode = H5C_decr__off;
  check(H5Pset_mdc_config(fapl.get(), &config), "metadata cache");
  return fapl;
}

bool frame_complete(hid_t file, int frame) {
  const std::string name = frame_group(frame);
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) return false;
  // A group that does not open was torn by a kill during its flush (its link reached the disk,
  // the file's new end did not): it is not complete.
  const hid_t id = H5Gopen2(file, name.c_str(), H5P_DEFAULT);
  if (id < 0) return false;
  Handle group(id, H5Gclose, name);
  try {
    return H5Aexists(group.get(), "complete") > 0 && read_int(group.get(), "complete") == 1;
  } catch (const Hdf5Failure&) {
    return false;
  }
}

// The first `keep` complete frames of `path` copied into a new dump that then replaces it: what a
// resume does when a torn frame's link cannot be removed (HDF5 must read the object to unlink it).
void rewrite_without_torn_frames(const std::string& path, int keep) {
  const DumpReader original(path);
  const std::string rewritten = temporary_path(path);
  {
    DumpWriter copy(rewritten, original.contents().scenario_yaml, original.contents().version);
    for (int frame = 0; frame < keep; ++frame) copy.write_frame(original.frame(frame));
    copy.close();
  }
  std::remove(xdmf_path(rewritten).c_str());  // append() writes the dump's own sidecar
  if (std::rename(rewritten.c_str(), path.c_str()) != 0) {
    std::remove(rewritten.c_str());
    throw RunError("cannot replace dump '" + path +
                   "' by its complete frames: " + std::strerror(errno));
  }
}

int count_complete_frames(hid_t file) {
  int frames = 0;
  while (frame_complete(file, frames)) ++frames;
  return frames;
}

struct DatasetShape {
  int count = 0;
  int components = 1;
  XdmfNumber number = XdmfNumber::kFloat32;
};

DatasetShape dataset_shape(hid_t dataset, const std::string& what) {
  DatasetShape shape;
  Handle type(H5Dget_type(dataset), H5Tclose, what);
  const H5T_class_t type_class = H5Tget_class(type.get());
  const std::size_t size = H5Tget_size(type.get());
  if (type_class == H5T_FLOAT && size == 4) {
    shape.number = XdmfNumber::kFloat32;
  } else if (type_class == H5T_FLOAT && size == 8) {
    shape.number = XdmfNumber::kFloat64;
  } else if (type_class == H5T_INTEGER && size == 4 && H5Tget_sign(type.get()) == H5T_SGN_NONE) {
    shape.number = XdmfNumber::kUInt32;
  } else {
    throw Hdf5Failure(what + " is not float32, float64 or uint32");
  }
  Handle space(H5Dget_space(dataset), H5Sclose, what);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (rank == 2 && dims[1] == 3) {
    shape.components = 3;
  } else if (rank != 1) {
    throw Hdf5Failure(what + " is neither (n) nor (n x 3)");
  }
  shape.count = static_cast<int>(dims[0]);
  return shape;
}

// Names of a group's members: frame groups track creation order (the snapshot's field order).
std::vector<std::string> link_names(hid_t group, H5_index_t order, const std::string& what) {
  std::vector<std::string> names;
  check(H5Literate(
            group, order, H5_ITER_INC, nullptr,
            [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
              static_cast<std::vector<std::string>*>(out)->emplace_back(name);
              return 0;
            },
            &names),
        what + " members");
  return names;
}

XdmfFrame frame_layout(hid_t file, int frame) {
  XdmfFrame layout;
  layout.group = frame_group(frame);
  Handle group(H5Gopen2(file, layout.group.c_str(), H5P_DEFAULT), H5Gclose, layout.group);
  layout.time = read_double(group.get(), "time");
  layout.count = static_cast<int>(read_int(group.get(), "count"));
  for (const std::string& name : link_names(group.get(), H5_INDEX_CRT_ORDER, layout.group)) {
    if (name == "tool_state") continue;
    const std::string what = layout.group + "/" + name;
    Handle dataset(H5Dopen2(group.get(), name.c_str(), H5P_DEFAULT), H5Dclose, what);
    const DatasetShape shape = dataset_shape(dataset.get(), what);
    layout.fields.push_back({name, shape.components, shape.number});
  }
  return layout;
}

void write_dataset(hid_t group, const std::string& name, hid_t file_type, hid_t memory_type,
                   const void* data, int count, int components) {
  const hsize_t dims[2] = {static_cast<hsize_t>(count), static_cast<hsize_t>(components)};
  Handle space(H5Screate_simple(components == 1 ? 1 : 2, dims, nullptr), H5Sclose, name);
  Handle dataset(H5Dcreate2(group, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                            H5P_DEFAULT),
                 H5Dclose, "dataset '" + name + "'");
  if (count > 0)
    check(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          "dataset '" + name + "'");
}

// The 0..count-1 vertex list the sidecar's Polyvertex topologies point to, written once per count.
void ensure_connectivity(hid_t file, int count) {
  const std::string name = xdmf_connectivity_dataset(count);
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0) return;
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link creation list");
  check(H5Pset_create_intermediate_group(lcpl.get(), 1), "link creation list");
  std::vector<std::uint32_t> vertices(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    vertices[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(i);
  const hsize_t dims[1] = {static_cast<hsize_t>(count)};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, name);
  Handle dataset(H5Dcreate2(file, name.c_str(), H5T_STD_U32LE, space.get(), lcpl.get(), H5P_DEFAULT,
                            H5P_DEFAULT),
                 H5Dclose, "dataset '" + name + "'");
  if (count > 0)
    check(
        H5Dwrite(dataset.get(), H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, vertices.data()),
        "dataset '" + name + "'");
}

// An empty field (no particles) carries no element type in the snapshot; it is stored as uint32.
void write_field(hid_t group, const SnapshotField& field, int count) {
  if (!field.f32.empty()) {
    write_dataset(group, field.name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, field.f32.data(), count,
                  field.components);
  } else if (!field.f64.empty()) {
    write_dataset(group, field.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, field.f64.data(), count,
                  field.components);
  } else {
    write_dataset(group, field.name, H5T_STD_U32LE, H5T_NATIVE_UINT32, field.u32.data(), count,
                  field.components);
  }
  Handle dataset(H5Dopen2(group, field.name.c_str(), H5P_DEFAULT), H5Dclose, field.name);
  write_string(dataset.get(), "unit", field.unit);
  write_int(dataset.get(), "restart", field.restart ? 1 : 0);
}

// Names the first inconsistency that would make the frame unreadable, or returns "".
std::string snapshot_problem(const Snapshot& s) {
  if (s.count < 0) return "particle count " + std::to_string(s.count) + " is negative";
  const SnapshotField* position = s.find("position");
  if (!position || position->components != 3) return "no 3-component 'position' field";
  for (std::size_t i = 0; i < s.fields.size(); ++i) {
    const SnapshotField& f = s.fields[i];
    const std::string field = "field '" + f.name + "'";
    if (f.name.empty() || f.name.find('/') != std::string::npos || f.name == "tool_state")
      return field + ": names must be non-empty, without '/', and not 'tool_state'";
    for (std::size_t j = 0; j < i; ++j)
      if (s.fields[j].name == f.name) return field + " appears twice";
    if (f.components != 1 && f.components != 3)
      return field + " has " + std::to_string(f.components) + " components (1 or 3 allowed)";
    const std::size_t expected = static_cast<std::size_t>(s.count) * f.components;
    const int filled = !f.f32.empty() + !f.f64.empty() + !f.u32.empty();
    const std::size_t size = f.f32.size() + f.f64.size() + f.u32.size();
    if (filled > 1 || size != expected)
      return field + " holds " + std::to_string(size) + " values in " + std::to_string(filled) +
             " arrays, expected " + std::to_string(expected) + " in one";
  }
  return "";
}

template <typename T>
void read_values(hid_t dataset, hid_t memory_type, std::vector<T>* values, std::size_t size,
                 const std::string& what) {
  // A damaged or hostile dump can declare a huge dataset with no data behind it.
  const hsize_t stored = H5Dget_storage_size(dataset);
  if (stored < size * sizeof(T))
    throw Hdf5Failure(what + " declares " + std::to_string(size) + " values but stores " +
                      std::to_string(stored) + " bytes");
  values->resize(size);
  if (size > 0)
    check(H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values->data()), what);
}

SnapshotField read_field(hid_t group, const std::string& name, const std::string& what, int count) {
  Handle dataset(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, what);
  const DatasetShape shape = dataset_shape(dataset.get(), what);
  if (shape.count != count)
    throw Hdf5Failure(what + " has " + std::to_string(shape.count) + " rows, the frame " +
                      std::to_string(count) + " particles");
  SnapshotField field;
  field.name = name;
  try {
    field.unit = read_string(dataset.get(), "unit");
    field.restart = read_int(dataset.get(), "restart") != 0;
  } catch (const Hdf5Failure& e) {
    throw Hdf5Failure(what + ": " + e.what());
  }
  field.components = shape.components;
  const std::size_t size = static_cast<std::size_t>(count) * shape.components;
  switch (shape.number) {
    case XdmfNumber::kFloat32:
      read_values(dataset.get(), H5T_NATIVE_FLOAT, &field.f32, size, what);
      break;
    case XdmfNumber::kFloat64:
      read_values(dataset.get(), H5T_NATIVE_DOUBLE, &field.f64, size, what);
      break;
    case XdmfNumber::kUInt32:
      read_values(dataset.get(), H5T_NATIVE_UINT32, &field.u32, size, what);
      break;
  }
  return field;
}

Snapshot read_frame(hid_t file, int frame) {
  const std::string name = frame_group(frame);
  Handle group(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose, name);
  Snapshot s;
  s.step = read_int(group.get(), "step");
  s.time = read_double(group.get(), "time");
  // Written since the adaptive dt; an older dump's frames are of fixed-dt runs, which ignore it.
  if (H5Aexists(group.get(), "max_acceleration") > 0)
    s.max_acceleration = read_double(group.get(), "max_acceleration");
  const long long count = read_int(group.get(), "count");
  if (count < 0 || count > std::numeric_limits<int>::max())
    throw Hdf5Failure(name + " count " + std::to_string(count) + " is out of range (allowed: 0.." +
                      std::to_string(std::numeric_limits<int>::max()) + ")");
  s.count = static_cast<int>(count);
  const std::string precision = read_string(group.get(), "precision");
  if (precision != "float" && precision != "double")
    throw Hdf5Failure(name + " precision '" + precision + "' is neither 'float' nor 'double'");
  s.precision = precision == "float" ? Precision::kFloat : Precision::kDouble;
  for (const std::string& dataset : link_names(group.get(), H5_INDEX_CRT_ORDER, name)) {
    const std::string what = name + "/" + dataset;
    if (dataset != "tool_state") {
      s.fields.push_back(read_field(group.get(), dataset, what, s.count));
      continue;
    }
    Handle tool(H5Dopen2(group.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose, what);
    const DatasetShape shape = dataset_shape(tool.get(), what);
    if (shape.number != XdmfNumber::kFloat64 || shape.components != 1)
      throw Hdf5Failure(what + " is not a float64 vector");
    read_values(tool.get(), H5T_NATIVE_DOUBLE, &s.tool_state, shape.count, what);
  }
  const std::string problem = read_frame_problem(s);
  if (!problem.empty()) throw Hdf5Failure(name + ": " + problem);
  return s;
}

// Opens a dump for reading or appending; every failure is the user's input being wrong.
hid_t open_dump(const std::string& path, unsigned flags) {
  const std::string problem = dump_file_problem(path);
  if (!problem.empty()) throw InputError("cannot read dump '" + path + "': " + problem);
  try {
    const hid_t file = check_id(H5Fopen(path.c_str(), flags, file_access().get()), "open");
    try {
      if (H5Aexists(file, "format") <= 0 || read_string(file, "format") != kFormat)
        throw Hdf5Failure("not a glasssim dump (no 'format' attribute '" + std::string(kFormat) +
                          "')");
      const long long version =
          H5Aexists(file, "format_version") > 0 ? read_int(file, "format_version") : -1;
      if (version != kFormatVersion)
        throw Hdf5Failure("format_version " + std::to_string(version) + " is not supported " +
                          "(allowed: " + std::to_string(kFormatVersion) + ")");
      if (H5Lexists(file, "/frames", H5P_DEFAULT) <= 0)
        throw Hdf5Failure("no '/frames' group (allowed: a dump glasssim wrote)");
      return file;
    } catch (...) {
      H5Fclose(file);
      throw;
    }
  } catch (const Hdf5Failure& e) {
    throw InputError("cannot read dump '" + path + "': " + e.what());
  }
}

}  // namespace

DumpWriter::DumpWriter(std::string path, hid_t file, std::vector<XdmfFrame> frames)
    : path_(std::move(path)), file_(file), frames_(std::move(frames)) {}

DumpWriter::DumpWriter(const std::string& path, const std::string& scenario_yaml,
                       const std::string& version)
    : path_(path) {
  ensure_output_directory(parent_directory(path));
  const std::string temporary = temporary_path(path);
  const QuietHdf5 quiet;
  try {
    file_ = check_id(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, file_access().get()),
                     "create");
    write_string(file_, "format", kFormat);
    write_int(file_, "format_version", kFormatVersion);
    write_string(file_, "glasssim_version", version);
    write_string(file_, "units", kUnits);
    write_string(file_, "scenario", scenario_yaml);
    write_int(file_, "frame_count", 0);
    Handle frames(H5Gcreate2(file_, "/frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                  "group '/frames'");
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
  } catch (const Hdf5Failure& e) {
    if (file_ >= 0) H5Fclose(file_);
    std::remove(temporary.c_str());
    throw RunError("cannot create dump '" + path + "': " + e.what());
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int rename_errno = errno;
    H5Fclose(file_);
    std::remove(temporary.c_str());
    throw RunError("cannot create dump '" + path + "': " + std::strerror(rename_errno));
  }
  try {
    write_xdmf(path_, frames_);
  } catch (...) {
    H5Fclose(file_);
    throw;
  }
}

DumpWriter DumpWriter::append(const std::string& path, int keep_frames) {
  const QuietHdf5 quiet;
  const hid_t file = open_dump(path, H5F_ACC_RDWR);
  DumpWriter writer(path, file, {});
  try {
    const int complete = count_complete_frames(file);
    const int keep = keep_frames < 0 ? complete : keep_frames;
    if (keep > complete)
      throw InputError("cannot resume dump '" + path + "': it has " + std::to_string(complete) +
                       " complete frames, fewer than the " + std::to_string(keep) + " to keep");
    bool torn = false;
    {
      Handle frames(H5Gopen2(file, "/frames", H5P_DEFAULT), H5Gclose, "group '/frames'");
      for (const std::string& name : link_names(frames.get(), H5_INDEX_NAME, "/frames")) {
        int index = -1;
        if (std::sscanf(name.c_str(), "%d", &index) == 1 && index >= keep &&
            H5Ldelete(frames.get(), name.c_str(), H5P_DEFAULT) < 0) {
          torn = true;
          break;
        }
      }
    }
    if (torn) {
      writer.close();
      rewrite_without_torn_frames(path, keep);
      return append(path, keep);
    }
    for (int frame = 0; frame < keep; ++frame) {
      writer.frames_.push_back(frame_layout(file, frame));
      ensure_connectivity(file, writer.frames_.back().count);  // dumps written before it existed
    }
    write_int(file, "frame_count", keep);
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush");
  } catch (const Hdf5Failure& e) {
    throw InputError("cannot resume dump '" + path + "': " + e.what());
  }
  write_xdmf(path, writer.frames_);
  return writer;
}

DumpWriter::DumpWriter(DumpWriter&& other) noexcept
    : path_(std::move(other.path_)),
      file_(std::exchange(other.file_, H5I_INVALID_HID)),
      broken_(std::exchange(other.broken_, false)),
      frames_(std::move(other.frames_)) {}

DumpWriter& DumpWriter::operator=(DumpWriter&& other) noexcept {
  if (this != &other) {
    if (file_ >= 0 && !broken_) H5Fclose(file_);
    path_ = std::move(other.path_);
    file_ = std::exchange(other.file_, H5I_INVALID_HID);
    broken_ = std::exchange(other.broken_, false);
    frames_ = std::move(other.frames_);
  }
  return *this;
}

DumpWriter::~DumpWriter() {
  if (file_ < 0 || broken_) return;
  const QuietHdf5 quiet;
  close_releasing_reserve(file_, path_);
}

void DumpWriter::close() {
  // After a failed write HDF5's state for the file is not to be trusted (closing it can crash):
  // the file stays as of its last flush, and the process exit closes the descriptor.
  if (file_ < 0 || broken_) return;
  const QuietHdf5 quiet;
  const herr_t status = close_releasing_reserve(std::exchange(file_, H5I_INVALID_HID), path_);
  if (status < 0) throw RunError("cannot close dump '" + path_ + "': " + hdf5_reason());
}

void DumpWriter::write_frame(const Snapshot& s) {
  const int frame = frames();
  const std::string context = "cannot write dump '" + path_ + "' frame " + std::to_string(frame);
  if (file_ < 0) throw RunError(context + ": the dump is closed");
  if (broken_) throw RunError(context + ": an earlier frame failed to write");
  const std::string problem = snapshot_problem(s);
  if (!problem.empty()) throw RunError(context + ": " + problem);
  const QuietHdf5 quiet;
  // Disk space for the whole frame first: HDF5 failing half-way through a flush would leave the
  // earlier frames' metadata half-updated, and every frame unreadable.
  const std::string no_space = reserve_frame_space(file_, s);
  if (!no_space.empty()) throw RunError(context + ": " + no_space);
  const std::string name = frame_group(frame);
  try {
    ensure_connectivity(file_, s.count);
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "group creation list");
    // Creation order keeps the snapshot's field order on read-back.
    check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          "group creation list");
    Handle group(H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose,
                 "group '" + name + "'");
    for (const SnapshotField& field : s.fields) write_field(group.get(), field, s.count);
    write_dataset(group.get(), "tool_state", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.tool_state.data(),
                  static_cast<int>(s.tool_state.size()), 1);
    write_int(group.get(), "step", s.step);
    write_double(group.get(), "time", s.time);
    write_double(group.get(), "max_acceleration", s.max_acceleration);
    write_int(group.get(), "count", s.count);
    write_string(group.get(), "precision", s.precision == Precision::kFloat ? "float" : "double");
    write_int(group.get(), "complete", 1);  // last: readers trust only groups marked complete
    write_int(file_, "frame_count", frame + 1);
    check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush");
    void* handle = nullptr;
    check(H5Fget_vfd_handle(file_, H5P_DEFAULT, &handle), "file handle");
    if (::fsync(*static_cast<int*>(handle)) != 0)
      throw Hdf5Failure(std::string("fsync: ") + std::strerror(errno));
    frames_.push_back(frame_layout(file_, frame));
  } catch (const Hdf5Failure& e) {
    // A failed frame leaves no group behind, so the next write_frame can use its number.
    if (H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0)
      H5Ldelete(file_, name.c_str(), H5P_DEFAULT);
    H5Eclear2(H5E_DEFAULT);
    broken_ = true;
    throw RunError(context + ": " + e.what());
  }
  write_xdmf(path_, frames_);
}

DumpReader::DumpReader(const std::string& path) : path_(path) {
  const QuietHdf5 quiet;
  file_ = open_dump(path, H5F_ACC_RDONLY);
  try {
    contents_.scenario_yaml = read_string(file_, "scenario");
    contents_.version = read_string(file_, "glasssim_version");
    contents_.frames = count_complete_frames(file_);
  } catch (const Hdf5Failure& e) {
    H5Fclose(file_);
    throw InputError("cannot read dump '" + path + "': " + e.what());
  }
}

DumpReader::~DumpReader() {
  const QuietHdf5 quiet;
  H5Fclose(file_);
}

Snapshot DumpReader::frame(int frame) const {
  const QuietHdf5 quiet;
  const int frames = contents_.frames;
  try {
    if (frame < -1 || frame >= frames || frames == 0)
      throw Hdf5Failure("frame " + std::to_string(frame) + " does not exist; the dump has " +
                        std::to_string(frames) + " complete frames (0.." +
                        std::to_string(frames - 1) + ", or -1 for the last)");
    return read_frame(file_, frame == -1 ? frames - 1 : frame);
  } catch (const Hdf5Failure& e) {
    throw InputError("cannot read dump '" + path_ + "': " + e.what());
  }
}

DumpContents read_dump_info(const std::string& path) {
  return DumpReader(path).contents();
}

Snapshot read_dump_frame(const std::string& path, int frame) {
  return DumpReader(path).frame(frame);
}

}  // namespace gs
