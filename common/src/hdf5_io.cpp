#include "cosim/common/hdf5_io.hpp"

#include <hdf5.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cosim::io {
namespace {

// HDF5 prints its own error stack by default; we report errors ourselves, with the file name.
void silence_hdf5() {
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw IoError("HDF5 file '" + path + "': " + what);
}

template <typename T>
hid_t native_type();
template <>
hid_t native_type<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
hid_t native_type<std::uint64_t>() {
  return H5T_NATIVE_UINT64;
}
template <>
hid_t native_type<std::int64_t>() {
  return H5T_NATIVE_INT64;
}

// Creates the intermediate groups of "a/b/c" as needed.
hid_t link_creation_plist() {
  hid_t plist = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(plist, 1);
  return plist;
}

template <typename T>
void write_dataset(hid_t file, const std::string& path, const std::string& name,
                   const std::vector<T>& values, hsize_t columns = 1) {
  const hsize_t dims[2] = {columns == 1 ? values.size() : values.size() / columns, columns};
  hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
  hid_t lcpl = link_creation_plist();
  hid_t set =
      H5Dcreate2(file, name.c_str(), native_type<T>(), space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  herr_t status = -1;
  if (set >= 0) {
    status = values.empty()
                 ? 0
                 : H5Dwrite(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(set);
  }
  H5Sclose(space);
  if (set < 0 || status < 0) fail(path, "cannot write dataset '" + name + "'");
}

template <typename T>
std::vector<T> read_dataset(hid_t file, const std::string& path, const std::string& name) {
  hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) fail(path, "has no dataset '" + name + "'");
  hid_t space = H5Dget_space(set);
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  std::vector<T> values(static_cast<std::size_t>(count));
  const herr_t status =
      count == 0 ? 0 : H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(set);
  if (status < 0) fail(path, "cannot read dataset '" + name + "'");
  return values;
}

template <typename T>
void write_attribute(hid_t file, const std::string& path, const std::string& name, hid_t type,
                     const T* value) {
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t attr = H5Acreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = attr >= 0 ? H5Awrite(attr, type, value) : -1;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  if (status < 0) fail(path, "cannot write attribute '" + name + "'");
}

template <typename T>
T read_attribute(hid_t file, const std::string& path, const std::string& name, hid_t type) {
  hid_t attr = H5Aopen(file, name.c_str(), H5P_DEFAULT);
  if (attr < 0) fail(path, "has no attribute '" + name + "'");
  T value{};
  const herr_t status = H5Aread(attr, type, &value);
  H5Aclose(attr);
  if (status < 0) fail(path, "cannot read attribute '" + name + "'");
  return value;
}

}  // namespace

std::string file_checksum(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open '" + path + "' to compute its checksum");
  uLong crc = crc32(0L, Z_NULL, 0);
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = in.gcount();
    if (got > 0)
      crc = crc32(crc, reinterpret_cast<const Bytef*>(buffer.data()), static_cast<uInt>(got));
  }
  char text[32];
  std::snprintf(text, sizeof text, "crc32:%08lx", crc);
  return text;
}

// ---- StateWriter -------------------------------------------------------------------------

StateWriter::StateWriter(std::string final_path)
    : final_path_(std::move(final_path)), temp_path_(final_path_ + ".tmp") {
  silence_hdf5();
  file_ = H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) fail(temp_path_, "cannot be created");
}

StateWriter::~StateWriter() {
  if (file_ >= 0) {
    H5Fclose(file_);
    std::remove(temp_path_.c_str());
  }
}

void StateWriter::put(const std::string& name, const std::vector<double>& values,
                      std::size_t columns) {
  write_dataset(file_, temp_path_, name, values, columns);
}
void StateWriter::put(const std::string& name, const std::vector<std::uint64_t>& values) {
  write_dataset(file_, temp_path_, name, values);
}
void StateWriter::put(const std::string& name, const std::vector<std::int64_t>& values) {
  write_dataset(file_, temp_path_, name, values);
}
void StateWriter::attribute(const std::string& name, double value) {
  write_attribute(file_, temp_path_, name, H5T_NATIVE_DOUBLE, &value);
}
void StateWriter::attribute(const std::string& name, std::int64_t value) {
  write_attribute(file_, temp_path_, name, H5T_NATIVE_INT64, &value);
}
void StateWriter::attribute(const std::string& name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  write_attribute(file_, temp_path_, name, type, value.c_str());
  H5Tclose(type);
}

std::string StateWriter::commit() {
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0 || H5Fclose(file_) < 0) {
    file_ = -1;
    std::remove(temp_path_.c_str());
    fail(temp_path_, "cannot be flushed to disk");
  }
  file_ = -1;
  std::error_code ec;
  std::filesystem::rename(temp_path_, final_path_, ec);
  if (ec) fail(final_path_, "cannot be renamed from its temporary name: " + ec.message());
  return file_checksum(final_path_);
}

// ---- StateReader -------------------------------------------------------------------------

StateReader::StateReader(std::string path, const std::string& expected_checksum)
    : path_(std::move(path)) {
  silence_hdf5();
  if (!std::filesystem::exists(path_)) fail(path_, "does not exist");
  if (!expected_checksum.empty()) {
    const std::string actual = file_checksum(path_);
    if (actual != expected_checksum) {
      fail(path_, "checksum is " + actual + " but " + expected_checksum +
                      " was recorded: the file is corrupt or belongs to another checkpoint");
    }
  }
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) fail(path_, "is not a readable HDF5 file");
}

StateReader::~StateReader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool StateReader::has(const std::string& name) const {
  return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0;
}
bool StateReader::has_attribute(const std::string& attribute) const {
  return H5Aexists(file_, attribute.c_str()) > 0;
}
std::vector<double> StateReader::doubles(const std::string& name) const {
  return read_dataset<double>(file_, path_, name);
}
std::vector<std::uint64_t> StateReader::u64s(const std::string& name) const {
  return read_dataset<std::uint64_t>(file_, path_, name);
}
std::vector<std::int64_t> StateReader::i64s(const std::string& name) const {
  return read_dataset<std::int64_t>(file_, path_, name);
}
double StateReader::number(const std::string& attribute) const {
  return read_attribute<double>(file_, path_, attribute, H5T_NATIVE_DOUBLE);
}
std::int64_t StateReader::integer(const std::string& attribute) const {
  return read_attribute<std::int64_t>(file_, path_, attribute, H5T_NATIVE_INT64);
}
void StateReader::require_code(const std::string& code) const {
  const std::string writer = text("code");
  if (writer != code) {
    fail(path_, "was written by '" + writer + "', not by " + code);
  }
}

std::string StateReader::text(const std::string& attribute) const {
  hid_t attr = H5Aopen(file_, attribute.c_str(), H5P_DEFAULT);
  if (attr < 0) fail(path_, "has no attribute '" + attribute + "'");
  hid_t type = H5Aget_type(attr);
  std::string value(H5Tget_size(type), '\0');
  const herr_t status = H5Aread(attr, type, value.data());
  H5Tclose(type);
  H5Aclose(attr);
  if (status < 0) fail(path_, "cannot read attribute '" + attribute + "'");
  value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
  return value;
}

// ---- FrameWriter -------------------------------------------------------------------------

FrameWriter::FrameWriter(std::string directory, std::string series, int dimension)
    : directory_(std::move(directory)), series_(std::move(series)), dimension_(dimension) {
  silence_hdf5();
}

std::string FrameWriter::frame_path(std::uint64_t index) const {
  char name[64];
  std::snprintf(name, sizeof name, "_%06llu.h5", static_cast<unsigned long long>(index));
  return directory_ + "/" + series_ + name;
}

namespace {

// Interleaves SoA components into N x 3 (ParaView wants three components; 2D gets z = 0).
std::vector<double> interleave3(const std::vector<const std::vector<double>*>& components,
                                std::size_t n) {
  std::vector<double> out(3 * n, 0.0);
  for (std::size_t c = 0; c < components.size() && c < 3; ++c) {
    for (std::size_t i = 0; i < n; ++i) out[3 * i + c] = (*components[c])[i];
  }
  return out;
}

}  // namespace

void FrameWriter::write(std::uint64_t step, double time, const std::vector<std::uint64_t>& ids,
                        const std::vector<const std::vector<double>*>& position,
                        const std::vector<FrameField>& fields) {
  const std::size_t n = ids.size();
  const std::uint64_t index = frames_written();
  {
    StateWriter file(frame_path(index));
    file.attribute("time", time);
    file.attribute("step", static_cast<std::int64_t>(step));
    file.attribute("dimension", static_cast<std::int64_t>(dimension_));
    file.put("ids", ids);
    file.put("position", interleave3(position, n), 3);
    for (const auto& field : fields) {
      for (const auto* component : field.components) {
        if (component->size() != n) {
          throw IoError("frame field '" + field.name + "' has " +
                        std::to_string(component->size()) + " values for " + std::to_string(n) +
                        " points");
        }
      }
      if (field.components.size() == 1) {
        file.put("fields/" + field.name, *field.components[0]);
      } else {
        file.put("fields/" + field.name, interleave3(field.components, n), 3);
      }
    }
    file.commit();
  }
  std::vector<std::pair<std::string, bool>> layout;
  for (const auto& field : fields) layout.emplace_back(field.name, field.components.size() > 1);
  grids_.push_back(grid_entry(index, time, n, layout));
  write_xdmf();
}

std::string FrameWriter::grid_entry(std::uint64_t index) const {
  const std::string path = frame_path(index);
  StateReader frame(path);
  const double time = frame.number("time");
  const std::size_t n = frame.u64s("ids").size();
  std::vector<std::pair<std::string, bool>> layout;
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t group = H5Gopen2(file, "fields", H5P_DEFAULT);
  if (group >= 0) {
    H5G_info_t info;
    H5Gget_info(group, &info);
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      char name[256];
      H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
      hid_t set = H5Dopen2(group, name, H5P_DEFAULT);
      hid_t space = H5Dget_space(set);
      const auto count = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
      H5Sclose(space);
      H5Dclose(set);
      layout.emplace_back(name, n > 0 && count == 3 * n);
    }
    H5Gclose(group);
  }
  H5Fclose(file);
  return grid_entry(index, time, n, layout);
}

std::string FrameWriter::grid_entry(std::uint64_t index, double time, std::size_t n,
                                    std::vector<std::pair<std::string, bool>> fields) const {
  // Sorted by name, as HDF5 lists them: a resumed run rewrites the same entries.
  std::sort(fields.begin(), fields.end());
  const std::string file_name = std::filesystem::path(frame_path(index)).filename().string();
  std::ostringstream grid;
  grid.precision(17);
  grid << "      <Grid Name=\"" << series_ << "_" << index << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << time << "\"/>\n"
       << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
       << "\" NodesPerElement=\"1\"/>\n"
       << "        <Geometry GeometryType=\"XYZ\">\n"
       << "          <DataItem Dimensions=\"" << n
       << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << file_name
       << ":/position</DataItem>\n"
       << "        </Geometry>\n";
  grid << "        <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">\n"
       << "          <DataItem Dimensions=\"" << n
       << "\" NumberType=\"UInt\" Precision=\"8\" Format=\"HDF\">" << file_name
       << ":/ids</DataItem>\n        </Attribute>\n";
  for (const auto& [name, vector] : fields) {
    grid << "        <Attribute Name=\"" << name << "\" AttributeType=\""
         << (vector ? "Vector" : "Scalar") << "\" Center=\"Node\">\n"
         << "          <DataItem Dimensions=\"" << n << (vector ? " 3" : "")
         << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << file_name << ":/fields/"
         << name << "</DataItem>\n        </Attribute>\n";
  }
  grid << "      </Grid>\n";
  return grid.str();
}

void FrameWriter::write_xdmf() const {
  const std::string path = directory_ + "/" + series_ + ".xdmf";
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp);
    out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
        << "    <Grid Name=\"" << series_
        << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& g : grids_) out << g;
    out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    if (!out) throw IoError("cannot write '" + temp + "'");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) throw IoError("cannot rename '" + temp + "' to '" + path + "': " + ec.message());
}

void FrameWriter::resume(std::uint64_t count) {
  grids_.clear();
  for (std::uint64_t i = 0; i < count; ++i) grids_.push_back(grid_entry(i));
  // Frames past the checkpoint belong to the abandoned part of the run.
  for (std::uint64_t i = count; std::filesystem::exists(frame_path(i)); ++i) {
    std::filesystem::remove(frame_path(i));
  }
  write_xdmf();
}

}  // namespace cosim::io
