// OpenSim storage files (io/storage.hpp): the published IK trajectory, round trips, and a named
// error for every rule (files written by the test).
#include "io/storage.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace footbench {
namespace {

const std::string kIkFile =
    std::string(FOOTBENCH_SOURCE_DIR) + "/reference_data/gait/IK_Guess_Full_GC.mot";

class StorageFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("footbench_storage_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  // The message of the InputError reading `text` as file `name` gives (labelled "bad.mot" etc.).
  std::string error_of(const std::string& name, const std::string& text) {
    return error_reading(write(name, text), name);
  }
  static std::string error_reading(const std::filesystem::path& p, const std::string& label) {
    try {
      read_storage(p, label);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  std::filesystem::path dir_;
};

// The published file (Falisse et al. 2019, data-informed guess): name line, version, nRows=100, nColumns=32, inDegrees=no,
// a header row with leading spaces and a trailing tab, space-padded values. Values as printed
// in the file (8 decimals, compared exactly: from_chars is correctly rounded).
TEST_F(StorageFile, ReadsPublishedInverseKinematics) {
  const StorageTable t = read_storage(kIkFile);
  EXPECT_EQ(t.name, "IK_average.mot");
  EXPECT_EQ(t.in_degrees, std::optional<bool>(false));
  EXPECT_EQ(t.find_metadata("version"), std::optional<std::string>("1"));
  ASSERT_EQ(t.rows(), 100);
  ASSERT_EQ(t.columns.size(), 32u);
  EXPECT_EQ(t.columns[0], "time");
  EXPECT_EQ(t.columns[1], "pelvis_tilt");
  EXPECT_EQ(t.columns[31], "elbow_flex_r");
  EXPECT_EQ(t.time()(0), 0.0);
  EXPECT_EQ(t.time()(1), 0.01038081);
  EXPECT_EQ(t.time()(99), 1.0277);
  EXPECT_EQ(t.column("pelvis_ty")(0), 0.90247401);
  EXPECT_EQ(t.column("pelvis_tilt")(2), 0.02022804);
  EXPECT_EQ(t.column("elbow_flex_r")(0), 0.26527200);
  EXPECT_FALSE(t.find_column("mtj_angle_r").has_value());
  EXPECT_THROW(t.column("mtj_angle_r"), std::out_of_range);
}

// Written and read back: the same columns, flags and every value bit for bit (shortest
// round-trip text), with the header of docs/results-format.md.
TEST_F(StorageFile, WrittenFileReadsBackExactly) {
  StorageTable t = read_storage(kIkFile);
  t.data(3, 5) = 1.0 / 3.0;
  t.data(4, 6) = -2.5e-300;
  t.data(5, 7) = 123456789.123456789;
  t.metadata.emplace_back("DataType", "double");
  const std::filesystem::path p = dir_ / "copy.mot";
  write_storage(p, t);
  const StorageTable back = read_storage(p);
  EXPECT_EQ(back.name, t.name);
  EXPECT_EQ(back.columns, t.columns);
  EXPECT_EQ(back.in_degrees, t.in_degrees);
  EXPECT_EQ(back.find_metadata("DataType"), std::optional<std::string>("double"));
  EXPECT_EQ(back.find_metadata("nRows"), std::optional<std::string>("100"));
  EXPECT_EQ(back.find_metadata("nColumns"), std::optional<std::string>("32"));
  ASSERT_EQ(back.data.rows(), t.data.rows());
  EXPECT_TRUE((back.data.array() == t.data.array()).all());
}

TEST_F(StorageFile, WriterWritesOpenSimHeader) {
  StorageTable t;
  t.name = "grf";
  t.in_degrees = true;
  t.columns = {"time", "ground_force_r_vx", "hip_flexion_r"};
  t.data.resize(2, 3);
  t.data << 0.0, 1.5, 10.0, 0.01, -2.0, 0.1;
  EXPECT_EQ(storage_text(t),
            "grf\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
            "time\tground_force_r_vx\thip_flexion_r\n0\t1.5\t10\n0.01\t-2\t0.1\n");
  // Without a name line, write_storage names it after the file.
  t.name.clear();
  write_storage(dir_ / "unnamed.sto", t);
  EXPECT_EQ(read_storage(dir_ / "unnamed.sto").name, "unnamed.sto");
}

// The writer refuses what the reader would refuse.
TEST_F(StorageFile, WriterRefusesTablesTheReaderWouldRefuse) {
  StorageTable t;
  t.name = "x";
  t.in_degrees = false;
  t.columns = {"time", "a"};
  t.data.resize(2, 2);
  t.data << 0.0, 1.0, 0.1, 2.0;
  EXPECT_NO_THROW(storage_text(t));
  StorageTable bad = t;
  bad.in_degrees.reset();
  EXPECT_THROW(storage_text(bad), std::invalid_argument);
  // ... but a .sto need not say inDegrees (found by tests/fuzz: the reader took such a .sto
  // and the writer refused it).
  const StorageTable back = parse_storage(storage_text(bad, StorageKind::kStorage), "x.sto", StorageKind::kStorage);
  EXPECT_FALSE(back.in_degrees.has_value());
  EXPECT_EQ(back.data, bad.data);
  bad = t;
  bad.columns = {"time", "time"};
  EXPECT_THROW(storage_text(bad), std::invalid_argument);
  bad = t;
  bad.data(1, 1) = NAN;
  EXPECT_THROW(storage_text(bad), std::invalid_argument);
  bad = t;
  bad.data(1, 0) = 0.0;
  EXPECT_THROW(storage_text(bad), std::invalid_argument);
  bad = t;
  bad.columns = {"Time", "a"};
  EXPECT_THROW(storage_text(bad), std::invalid_argument);
}

// Whitespace-separated header row, spaces and tabs mixed in rows, '\r\n' line ends, blank
// lines, '+' signs, free description lines; a .sto without inDegrees is accepted.
TEST_F(StorageFile, ReadsWhitespaceVariantsAndStorageWithoutInDegrees) {
  const StorageTable t = read_storage(
      write("states.sto", "states\r\nsome description\r\nnRows=2\r\n\r\nendheader\r\n"
                          "time  a   b\r\n0 +1 \t2e-3\r\n\r\n0.5\t-1\t  3\r\n\r\n"),
      "states.sto");
  EXPECT_EQ(t.name, "states");
  EXPECT_EQ(t.description, std::vector<std::string>{"some description"});
  EXPECT_FALSE(t.in_degrees.has_value());
  EXPECT_EQ(t.columns, (std::vector<std::string>{"time", "a", "b"}));
  ASSERT_EQ(t.rows(), 2);
  EXPECT_EQ(t.data(0, 1), 1.0);
  EXPECT_EQ(t.data(0, 2), 2e-3);
  EXPECT_EQ(t.data(1, 0), 0.5);
  EXPECT_EQ(t.data(1, 2), 3.0);
  // Underflow reads as the nearest double (0 here), not as an error.
  const StorageTable tiny = read_storage(write("tiny.sto", "endheader\ntime a\n0 1e-400\n"), "tiny.sto");
  EXPECT_EQ(tiny.data(0, 1), 0.0);
}

const std::string kHead = "m\nversion=1\ninDegrees=yes\nendheader\n";

// One bad file per rule: file name, text, the exact message.
struct BadFile {
  const char* name;
  std::string text;
  const char* message;
};

TEST_F(StorageFile, NamedErrorsForBadFiles) {
  const BadFile cases[] = {
      {"bad.mot", "m\nversion=1\ninDegrees=yes\ntime\ta\n0\t1\n",
       "bad.mot: endheader: missing: the header must end with a line `endheader`"},
      {"bad.mot", kHead + "Time\ta\n0\t1\n",
       "bad.mot: line 5, column 1 = \"Time\": the first column must be named time"},
      {"bad.mot", kHead + "time\ta\tb\ta\n0\t1\t2\t3\n",
       "bad.mot: line 5, column 4 = \"a\": duplicate column name (also column 2)"},
      {"bad.mot", kHead + "time\t\tb\n0\t1\t2\n",
       "bad.mot: line 5, column 2 = \"\": empty column name"},
      {"bad.mot", kHead + "time\ta\n0\t1\n0.1\tabc\n",
       "bad.mot: line 7, column 2 (a) = \"abc\": must be a number"},
      {"bad.mot", kHead + "time\ta\n0\t1\n0.1\t1.5x\n",
       "bad.mot: line 7, column 2 (a) = \"1.5x\": must be a number"},
      {"bad.mot", kHead + "time\ta\n0\tNaN\n",
       "bad.mot: line 6, column 2 (a) = NaN: must be a finite number"},
      {"bad.mot", kHead + "time\ta\n0\t-inf\n",
       "bad.mot: line 6, column 2 (a) = -inf: must be a finite number"},
      {"bad.mot", kHead + "time\ta\n0\t1e999\n",
       "bad.mot: line 6, column 2 (a) = 1e999: must be a finite number"},
      {"bad.mot", kHead + "time\ta\tb\n0\t1\t2\n0.1\t1\n",
       "bad.mot: line 7 = 2 values: a row must have 3 values, one per column of the header row (line 5)"},
      {"bad.mot", kHead + "time\ta\n0\t1\t2\n",
       "bad.mot: line 6 = 3 values: a row must have 2 values, one per column of the header row (line 5)"},
      {"bad.mot", kHead + "time\ta\n0\t1\n0.1\t1\n0.1\t1\n",
       "bad.mot: line 8, column 1 (time) = 0.1: time must be strictly increasing (previous row: 0.1)"},
      {"bad.mot", kHead + "time\ta\n0.2\t1\n0.1\t1\n",
       "bad.mot: line 7, column 1 (time) = 0.1: time must be strictly increasing (previous row: 0.2)"},
      {"bad.mot", "m\nversion=1\nendheader\ntime\ta\n0\t1\n",
       "bad.mot: inDegrees: missing: a .mot file must say inDegrees=yes or inDegrees=no"},
      {"bad.mot", "m\ninDegrees=true\nendheader\ntime\ta\n0\t1\n",
       "bad.mot: inDegrees = true: must be yes or no"},
      {"bad.mot", kHead + "time\ta\n",
       "bad.mot: line 5: no data rows after the header row"},
      {"bad.mot", kHead + "\n\n",
       "bad.mot: header row: missing: no column names after endheader"},
      {"bad.mot", "m\nnRows=3\ninDegrees=no\nendheader\ntime\ta\n0\t1\n1\t2\n",
       "bad.mot: nRows = 3: disagrees with the data: 2 data rows"},
      {"bad.mot", "m\nnColumns=3\ninDegrees=no\nendheader\ntime\ta\n0\t1\n",
       "bad.mot: nColumns = 3: disagrees with the data: 2 columns (time included)"},
      {"bad.mot", "m\nnRows=two\ninDegrees=no\nendheader\ntime\ta\n0\t1\n",
       "bad.mot: nRows = two: must be an integer"},
      {"bad.mot", "m\ninDegrees=no\ninDegrees=yes\nendheader\ntime\ta\n0\t1\n",
       "bad.mot: line 3 = \"inDegrees=yes\": metadata key inDegrees given twice"},
      {"bad.mot", "m\n=3\ninDegrees=no\nendheader\ntime\ta\n0\t1\n",
       "bad.mot: line 2 = \"=3\": metadata line without a key"},
      {"bad.csv", kHead + "time\ta\n0\t1\n",
       "bad.csv: file = \"bad.csv\": an OpenSim storage file must end in .mot or .sto"},
  };
  for (const BadFile& c : cases) EXPECT_EQ(error_of(c.name, c.text), c.message);
  EXPECT_EQ(error_reading(dir_ / "absent.sto", "absent.sto"), "absent.sto: file: no such file");
}

}  // namespace
}  // namespace footbench
