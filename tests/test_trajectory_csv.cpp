// The trajectory CSV: its header, one row per particle per frame, and positions and velocities
// written with 17 significant digits, so that reading them back gives the same doubles.
#include "io/trajectory_csv.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace vdem;

namespace {

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');)
    out.push_back(f);
  return out;
}

std::string temp_file(const std::string& name) {
  return vdem::test::temp_path("vdem_test_trajectory_csv", name);
}

} // namespace

TEST(TrajectoryCsv, HeaderAndOneRowPerParticlePerFrame) {
  const std::string path = temp_file("rows.csv");
  Particles p;
  p.add(Vec3(1, 2, 3), Vec3(4, 5, 6), 0.1, 1000, 0, 7);
  p.add(Vec3(-1, -2, -3), Vec3(0, 0, 0), 0.1, 1000, 0, 9);
  p.contacts[1] = 2;
  {
    TrajectoryCsvWriter w(path);
    w.write(0.0, p);
    w.write(0.5, p);
    w.close();
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 1u + 2u * 2u);
  EXPECT_EQ(lines[0], "time,id,x,y,z,vx,vy,vz,contacts");
  EXPECT_EQ(lines[1], "0,7,1,2,3,4,5,6,0");
  EXPECT_EQ(lines[2], "0,9,-1,-2,-3,0,0,0,2");
  EXPECT_EQ(fields(lines[3])[0], "0.5");
  EXPECT_EQ(fields(lines[4])[1], "9");
}

TEST(TrajectoryCsv, SeventeenDigitsRoundTrip) {
  // Values whose shortest exact decimal form needs 17 digits (0.1 + 0.2 = 0.30000000000000004)
  // or many more (1/3, pi * 1e-7): each must read back as the same double.
  const std::string path = temp_file("round_trip.csv");
  const double values[] = {0.1 + 0.2, 1.0 / 3.0,     -2.0 / 7.0, 3.141592653589793e-7,
                           1e300,     -6.02214076e23};
  Particles p;
  p.add(Vec3(values[0], values[1], values[2]), Vec3(values[3], values[4], values[5]), 0.1, 1000, 0,
        0);
  {
    TrajectoryCsvWriter w(path);
    w.write(0.25, p);
    w.close();
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 2u);
  const auto f = fields(lines[1]);
  ASSERT_EQ(f.size(), 9u);
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(std::strtod(f[2 + k].c_str(), nullptr), values[k]) << "column " << 2 + k;
  // 0.30000000000000004 is the shortest form that gives back 0.1 + 0.2.
  EXPECT_EQ(f[2], "0.30000000000000004");
}

TEST(TrajectoryCsv, UncreatableFileThrowsNamingIt) {
  const std::string path = "/proc/vdem_no_such_dir/x.csv";
  try {
    TrajectoryCsvWriter w(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(TrajectoryCsv, WriteErrorsNameTheFile) {
  // A full device (/dev/full fails every write with ENOSPC): the rows sit in stdio's buffer
  // until it fills or the file is closed, and either way the error names the file (fmt's own
  // message, "cannot write to file", does not).
  Particles p;
  p.add(Vec3(1, 2, 3), Vec3(4, 5, 6), 0.1, 1000, 0, 7);
  const auto message = [&](int frames) {
    try {
      TrajectoryCsvWriter w("/dev/full");
      for (int k = 0; k < frames; ++k)
        w.write(0.1 * k, p);
      w.close();
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const int frames : {1, 1000}) // an error at close, one while writing
    EXPECT_EQ(message(frames), "/dev/full: cannot be written: No space left on device")
        << frames << " frames";
}

TEST(TrajectoryCsv, NoFileUnderItsNameUntilItIsWhole) {
  // The rows go to NAME.part; close() gives the file its name. A writer dropped without close()
  // (an exception, a crash) leaves only NAME.part, whose name says it is incomplete.
  const std::string path = temp_file("whole.csv");
  std::filesystem::remove(path);
  Particles p;
  p.add(Vec3(1, 2, 3), Vec3(4, 5, 6), 0.1, 1000, 0, 7);
  {
    TrajectoryCsvWriter w(path);
    w.write(0.0, p);
    w.flush();
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::exists(path + ".part"));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  {
    TrajectoryCsvWriter w(path);
    w.write(0.0, p);
    w.close();
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
  EXPECT_EQ(lines_of(path).size(), 2u);
}

TEST(TrajectoryCsv, ResumingDropsTheRowsWrittenAfterTheCheckpoint) {
  // A run checkpointed after its first frame wrote a second and crashed (NAME.part is left);
  // the resumed run continues from the checkpoint's length: the second frame is gone, the third
  // follows the first. The same from a run that closed its file (NAME).
  Particles p;
  p.add(Vec3(1, 2, 3), Vec3(4, 5, 6), 0.1, 1000, 0, 7);
  for (const bool closed : {false, true}) {
    const std::string path = temp_file(closed ? "resume_closed.csv" : "resume_crashed.csv");
    std::filesystem::remove(path);
    long long at = 0;
    {
      TrajectoryCsvWriter w(path);
      w.write(0.5, p);
      at = w.flush();
      w.write(1.5, p);
      if (closed)
        w.close();
    }
    {
      TrajectoryCsvWriter w(path, at);
      w.write(2.5, p);
      w.close();
    }
    const auto lines = lines_of(path);
    ASSERT_EQ(lines.size(), 3u) << closed;
    EXPECT_EQ(fields(lines[1])[0], "0.5");
    EXPECT_EQ(fields(lines[2])[0], "2.5");
    EXPECT_FALSE(std::filesystem::exists(path + ".part"));
    // A file shorter than the checkpoint counted is not this run's: refused, naming it.
    EXPECT_THROW(TrajectoryCsvWriter(path, 1000000), std::runtime_error);
  }
}

TEST(TrajectoryCsv, RotatingParticlesGetSpinColumnsAfterTheOthers) {
  // A scene whose particles rotate writes wx, wy, wz (17 digits) after the contact count; one
  // that does not keeps the nine columns.
  const std::string path = temp_file("spin.csv");
  Particles p;
  p.add(Vec3(1, 2, 3), Vec3(4, 5, 6), 0.1, 1000, 0, 7);
  p.enable_rotation();
  p.angular_velocity[0] = Vec3(-1.0 / 3.0, 0.0, 250.5);
  {
    TrajectoryCsvWriter w(path);
    w.write(0.0, p);
    w.close();
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "time,id,x,y,z,vx,vy,vz,contacts,wx,wy,wz");
  const auto f = fields(lines[1]);
  ASSERT_EQ(f.size(), 12u);
  EXPECT_EQ(f[8], "0");
  EXPECT_EQ(std::strtod(f[9].c_str(), nullptr), -1.0 / 3.0);
  EXPECT_EQ(f[10], "0");
  EXPECT_EQ(f[11], "250.5");
}

TEST(TrajectoryCsv, AFileClosedBeforeAnyFrameStillHasItsHeader) {
  const std::string path = temp_file("empty.csv");
  {
    TrajectoryCsvWriter w(path);
    w.close();
  }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "time,id,x,y,z,vx,vy,vz,contacts");
}
