#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cosim/common/hdf5_io.hpp"

namespace fs = std::filesystem;
using namespace cosim::io;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("cosim_test_" + name + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(StateFile, RoundTripAndChecksum) {
  const auto dir = fresh_dir("state");
  const std::string path = (dir / "state.h5").string();
  std::string checksum;
  {
    StateWriter w(path);
    w.put("x", std::vector<double>{1.0, 2.5, -3.0});
    w.put("ids", std::vector<std::uint64_t>{7, 8, 9});
    w.attribute("time", 0.25);
    w.attribute("code", std::string("test"));
    EXPECT_FALSE(fs::exists(path)) << "the final name must appear only at commit";
    checksum = w.commit();
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  EXPECT_EQ(checksum, file_checksum(path));
  StateReader r(path, checksum);
  EXPECT_EQ(r.doubles("x"), (std::vector<double>{1.0, 2.5, -3.0}));
  EXPECT_EQ(r.u64s("ids"), (std::vector<std::uint64_t>{7, 8, 9}));
  EXPECT_EQ(r.number("time"), 0.25);
  EXPECT_EQ(r.text("code"), "test");
  fs::remove_all(dir);
}

TEST(StateFile, CheckpointOfAnotherCodeIsRefused) {
  const auto dir = fresh_dir("code");
  const std::string path = (dir / "solid.h5").string();
  const std::string checksum = write_checkpoint(path, "dem", 3, [](StateWriter& file) {
    file.put("x", std::vector<double>{1.0});
  });
  StateReader file(path, checksum);
  EXPECT_NO_THROW(file.require_code("dem"));
  EXPECT_EQ(file.integer("frames_written"), 3);
  try {
    file.require_code("isph");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("was written by 'dem', not by isph"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(StateFile, UncommittedWriterLeavesNothing) {
  const auto dir = fresh_dir("abandon");
  {
    StateWriter w((dir / "s.h5").string());
    w.put("x", std::vector<double>{1});
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(StateFile, CorruptFileIsRefusedByName) {
  const auto dir = fresh_dir("corrupt");
  const std::string path = (dir / "state.h5").string();
  std::string checksum;
  {
    StateWriter w(path);
    w.put("x", std::vector<double>(100, 1.0));
    checksum = w.commit();
  }
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-20, std::ios::end);
    f.put('\x5a');
  }
  try {
    StateReader r(path, checksum);
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos);
  }
  std::ofstream(dir / "junk.h5") << "not hdf5";
  EXPECT_THROW(StateReader((dir / "junk.h5").string()), IoError);
  fs::remove_all(dir);
}

TEST(FrameWriter, WritesFramesAndXdmf) {
  const auto dir = fresh_dir("frames");
  FrameWriter frames(dir.string(), "solid", 2);
  std::vector<std::uint64_t> ids{1, 2};
  std::vector<double> x{0.0, 1.0}, y{2.0, 3.0}, d{0.1, 0.2};
  frames.write(0, 0.0, ids, {&x, &y}, {{"diameter", {&d}}, {"velocity", {&x, &y}}});
  frames.write(5, 0.5, ids, {&x, &y}, {{"diameter", {&d}}, {"velocity", {&x, &y}}});
  EXPECT_EQ(frames.frames_written(), 2u);
  std::ifstream xdmf(dir / "solid.xdmf");
  std::stringstream text;
  text << xdmf.rdbuf();
  EXPECT_NE(text.str().find("solid_000001.h5:/position"), std::string::npos);
  EXPECT_NE(text.str().find("<Time Value=\"0.5\"/>"), std::string::npos);
  EXPECT_NE(text.str().find("Name=\"velocity\" AttributeType=\"Vector\""), std::string::npos);
  StateReader frame((dir / "solid_000001.h5").string());
  EXPECT_EQ(frame.doubles("position"), (std::vector<double>{0, 2, 0, 1, 3, 0}));

  FrameWriter resumed(dir.string(), "solid", 2);
  resumed.resume(1);
  EXPECT_FALSE(fs::exists(dir / "solid_000001.h5"));
  EXPECT_EQ(resumed.frames_written(), 1u);
  fs::remove_all(dir);
}
