// HDF5 files of the run: checkpoint state files (written to a temporary name, then renamed, and
// identified by a checksum) and output frames of particles with an XDMF sidecar that ParaView
// opens as a time series.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace cosim::io {

// Thrown for any file that cannot be written or read; the message names the file and item.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "crc32:XXXXXXXX" of the file's bytes.
std::string file_checksum(const std::string& path);

class StateWriter {
 public:
  explicit StateWriter(std::string final_path);
  ~StateWriter();  // discards the temporary file unless commit() ran
  StateWriter(const StateWriter&) = delete;
  StateWriter& operator=(const StateWriter&) = delete;

  // `columns` > 1 stores an N x columns array (values row-major).
  void put(const std::string& name, const std::vector<double>& values, std::size_t columns = 1);
  void put(const std::string& name, const std::vector<std::uint64_t>& values);
  void put(const std::string& name, const std::vector<std::int64_t>& values);
  void attribute(const std::string& name, double value);
  void attribute(const std::string& name, std::int64_t value);
  void attribute(const std::string& name, const std::string& value);

  // Flushes, renames to the final path and returns the file's checksum.
  std::string commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  std::int64_t file_ = -1;
};

class StateReader {
 public:
  // Refuses a file that is missing, not HDF5, or whose checksum differs from `expected_checksum`
  // (when given).
  explicit StateReader(std::string path, const std::string& expected_checksum = "");
  ~StateReader();
  StateReader(const StateReader&) = delete;
  StateReader& operator=(const StateReader&) = delete;

  bool has(const std::string& name) const;
  bool has_attribute(const std::string& attribute) const;
  std::vector<double> doubles(const std::string& name) const;
  std::vector<std::uint64_t> u64s(const std::string& name) const;
  std::vector<std::int64_t> i64s(const std::string& name) const;
  double number(const std::string& attribute) const;
  // Refuses a partner checkpoint written by another code (its "code" attribute).
  void require_code(const std::string& code) const;
  std::int64_t integer(const std::string& attribute) const;
  std::string text(const std::string& attribute) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::int64_t file_ = -1;
};

// A partner checkpoint: the writer's code name and its frame count around the solver's own
// datasets (written by `write_state(StateWriter&)`). Returns the checksum.
template <typename WriteState>
std::string write_checkpoint(const std::string& path, const std::string& code,
                             std::uint64_t frames_written, WriteState&& write_state) {
  StateWriter file(path);
  file.attribute("code", code);
  file.attribute("frames_written", static_cast<std::int64_t>(frames_written));
  write_state(file);
  return file.commit();
}

// Opens a partner checkpoint (checksum and writer code checked), hands it to
// `read_state(const StateReader&)` and returns the frame count it recorded.
template <typename ReadState>
std::uint64_t read_checkpoint(const std::string& path, const std::string& checksum,
                              const std::string& code, ReadState&& read_state) {
  StateReader file(path, checksum);
  file.require_code(code);
  read_state(file);
  return static_cast<std::uint64_t>(file.integer("frames_written"));
}

// One field of a frame: `components` are the SoA arrays (1 for a scalar, the dimension for a
// vector), each with one value per point.
struct FrameField {
  std::string name;
  std::vector<const std::vector<double>*> components;
};

// Writes <directory>/<series>_NNNNNN.h5 per frame and keeps <directory>/<series>.xdmf listing
// all frames, rewritten atomically after each one.
class FrameWriter {
 public:
  FrameWriter(std::string directory, std::string series, int dimension);

  void write(std::uint64_t step, double time, const std::vector<std::uint64_t>& ids,
             const std::vector<const std::vector<double>*>& position,
             const std::vector<FrameField>& fields);

  std::uint64_t frames_written() const { return static_cast<std::uint64_t>(grids_.size()); }

  // After a restart: adopt the first `count` frames already on disk and continue after them.
  void resume(std::uint64_t count);

 private:
  std::string frame_path(std::uint64_t index) const;
  std::string grid_entry(std::uint64_t index) const;  // from the frame file (resume)
  // XDMF grid of a frame: its fields as (name, is a vector).
  std::string grid_entry(std::uint64_t index, double time, std::size_t n,
                         std::vector<std::pair<std::string, bool>> fields) const;
  void write_xdmf() const;

  std::string directory_;
  std::string series_;
  int dimension_;
  std::vector<std::string> grids_;
};

}  // namespace cosim::io
