// The structure description reader: the embedded default parses, and bad descriptions are refused with a
// ConfigError whose message names the offending key path (the command line maps this type to exit code 2).
#include "core/spec_json.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace rtb {
namespace {

nlohmann::json default_doc() { return nlohmann::json::parse(default_antenna_json()); }

// Expects parse_structure_spec to throw a ConfigError whose message contains every fragment.
void expect_error(const nlohmann::json& doc, std::initializer_list<const char*> fragments) {
  try {
    parse_structure_spec(doc.dump(), "test.json");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const char* f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg;
  }
}

TEST(SpecJson, EmbeddedDefaultIsThePapersFivePlateAntenna) {
  const auto s = default_antenna_spec();
  EXPECT_EQ(s.plates.size(), 5u);
  EXPECT_EQ(s.actuators.size(), 40u);
  int lower_left = 0;
  for (const auto& a : s.actuators) lower_left += a.point.plate == "lower_left";
  EXPECT_EQ(lower_left, 8);  // the paper's eight actuators on the lower-left plate
  ASSERT_TRUE(s.surface.focal_length.has_value());
  // Sandwich 70 mm total (paper, Section 2).
  EXPECT_NEAR(s.plate_materials.at("reflector_sandwich").total_thickness(), 0.070, 1e-12);
}

TEST(SpecJson, UnknownKeyIsAnErrorNamingIt) {
  auto d = default_doc();
  d["plates"][2]["colour"] = "red";
  expect_error(d, {"test.json", "plates[2].colour", "unknown key"});
}

TEST(SpecJson, MissingSourceOfAMaterialIsAnError) {
  auto d = default_doc();
  d["beam_materials"]["m55j_box"].erase("source");
  expect_error(d, {"beam_materials.m55j_box.source", "missing"});
}

TEST(SpecJson, ClockwiseOutlineIsRefused) {
  auto d = default_doc();
  std::swap(d["plates"][0]["corners_m"][1], d["plates"][0]["corners_m"][3]);
  expect_error(d, {"plates[0].corners_m", "counter-clockwise"});
}

TEST(SpecJson, ReferenceToAnUnknownTrussNodeIsRefused) {
  auto d = default_doc();
  d["actuators"][3]["truss_node"] = "nowhere";
  expect_error(d, {"actuators[3].truss_node", "nowhere"});
}

TEST(SpecJson, WrongTypeAndRangeAreNamed) {
  auto d = default_doc();
  d["plate_materials"]["reflector_sandwich"]["face"]["nu"] = 0.7;
  expect_error(d, {"plate_materials.reflector_sandwich.face.nu", "(-1, 0.5)"});
  d = default_doc();
  d["piezo_stacks"]["pzt_stack"]["layers"] = "many";
  expect_error(d, {"piezo_stacks.pzt_stack.layers", "integer"});
  // Integers beyond the int range, signed or unsigned beyond the signed 64-bit range, are refused by value
  // rather than wrapped.
  d = default_doc();
  d["piezo_stacks"]["pzt_stack"]["layers"] = 4294967897LL;
  expect_error(d, {"piezo_stacks.pzt_stack.layers", "integer in 1..1000000, found 4294967897"});
  d = default_doc();
  d["piezo_stacks"]["pzt_stack"]["layers"] = 18446744073709551000ULL;
  expect_error(d, {"piezo_stacks.pzt_stack.layers", "found 18446744073709551000"});
}

// The default description as indented text with the value at `pointer` replaced by the literal `token`
// (which nlohmann could not produce itself: 1e400, NaN), and the line (from 1) on which it stands.
std::pair<std::string, int> text_with_literal(const std::string& pointer, const std::string& token) {
  auto d = default_doc();
  d[nlohmann::json::json_pointer(pointer)] = "@LITERAL@";
  std::string text = d.dump(2);
  const auto at = text.find("\"@LITERAL@\"");
  text.replace(at, 11, token);
  return {text, 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'))};
}

std::string error_of(const std::string& text) {
  try {
    parse_structure_spec(text, "test.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SpecJson, OverflowingNumberNamesFileLineAndKey) {
  const auto [text, line] = text_with_literal("/plate_materials/reflector_sandwich/face/E_Pa", "1e400");
  const auto msg = error_of(text);
  for (const std::string& f : {std::string("test.json: line ") + std::to_string(line) + ", column",
                              std::string("plate_materials.reflector_sandwich.face.E_Pa"), std::string("1e400"),
                              std::string("does not fit in a double")}) {
    EXPECT_NE(msg.find(f), std::string::npos) << msg;
  }
}

TEST(SpecJson, OverflowingCoordinateNamesTheArrayElement) {
  const auto [text, line] = text_with_literal("/truss/nodes/3/position_m/2", "-1e400");
  const auto msg = error_of(text);
  EXPECT_NE(msg.find("line " + std::to_string(line) + ","), std::string::npos) << msg;
  EXPECT_NE(msg.find("truss.nodes[3].position_m[2]"), std::string::npos) << msg;
}

TEST(SpecJson, AKeyWrittenTwiceInOneObjectIsRefusedNamingItsPath) {
  // JSON parsers keep one of the two values silently; the same key in different objects (every plate has a name)
  // is legal and read by every other test from the default description.
  for (const auto& [pointer, path] : {std::pair<std::string, std::string>{"/plates/1/name", "plates[1].name"},
                                      {"/plate_materials/reflector_sandwich/face/E_Pa",
                                       "plate_materials.reflector_sandwich.face.E_Pa"}}) {
    const std::string key = path.substr(path.rfind('.') + 1);
    const auto [text, line] = text_with_literal(pointer, "1, \"" + key + "\": 2");
    const auto msg = error_of(text);
    EXPECT_NE(msg.find("test.json (" + path + "): the key appears twice"), std::string::npos) << msg;
  }
}

TEST(SpecJson, NanAndInfinityAreRefusedNamingTheKey) {
  for (const char* token : {"NaN", "Infinity", "-Infinity"}) {
    const auto [text, line] = text_with_literal("/plates/1/corners_m/2/0", token);
    const auto msg = error_of(text);
    EXPECT_NE(msg.find("line " + std::to_string(line) + ","), std::string::npos) << msg;
    EXPECT_NE(msg.find("plates[1].corners_m[2][0]"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not JSON numbers"), std::string::npos) << msg;
  }
}

TEST(SpecJson, DivisionsBeyondTheIntRangeDoNotWrap) {
  auto d = default_doc();
  d["plates"][0]["divisions"] = {4294967297LL, 14};  // 2^32 + 1: wraps to 1 in a 32-bit int
  expect_error(d, {"plates[0].divisions[0]", "1..400", "4294967297"});
  d["plates"][0]["divisions"] = {14, 2.5};
  expect_error(d, {"plates[0].divisions[1]", "integer"});
}

TEST(SpecJson, TrussMemberElementsOutOfRangeAreNamed) {
  auto d = default_doc();
  d["truss"]["members"][0]["elements"] = 0;
  expect_error(d, {"truss.members[0].elements", "found 0"});
}

std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("rtb_spec_json_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Expects load_structure_spec(path) to throw a ConfigError containing `fragment`.
void expect_load_error(const std::filesystem::path& path, const char* fragment) {
  try {
    load_structure_spec(path);
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SpecJson, DirectoryAsDescriptionIsNamedAsSuch) {
  const auto dir = scratch_dir();
  expect_load_error(dir, "is a directory");
  std::filesystem::remove_all(dir);
}

TEST(SpecJson, UnreadableFileIsNamedAsSuch) {
  const auto dir = scratch_dir();
  const auto file = dir / "locked.json";
  std::ofstream(file) << default_antenna_json();
  std::filesystem::permissions(file, std::filesystem::perms::none);
  const bool readable = bool(std::ifstream(file));  // root reads it anyway
  if (!readable) {
    try {
      load_structure_spec(file);
      ADD_FAILURE() << "an unreadable file was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot be read"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
  if (readable) GTEST_SKIP() << "running as root: every file is readable";
}

// Bad inputs of the kinds a user makes, each refused naming the item (docs/errors.md): a document that is not an
// object, an empty file, duplicate names, a plate of three corners, a member between one node, an actuator on a
// missing node or plate, wrong types and an empty required array element. A UTF-8 byte-order mark is not an error
// (RFC 8259 lets a parser ignore it; nlohmann skips it), so the default antenna with one still parses.
TEST(SpecJson, AuditedBadInputsNameTheItem) {
  EXPECT_THROW(
      {
        try {
          parse_structure_spec("[1, 2, 3]", "array.json");
        } catch (const ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find("array.json: the document: expected an object, found array"),
                    std::string::npos) << e.what();
          throw;
        }
      },
      ConfigError);
  EXPECT_THROW(parse_structure_spec("", "empty.json"), ConfigError);
  auto doc = default_doc();
  doc["plates"][1]["name"] = "retainer";
  expect_error(doc, {"plates[1].name", "duplicate plate name 'retainer'"});
  doc = default_doc();
  doc["actuators"][1]["name"] = doc["actuators"][0]["name"];
  expect_error(doc, {"actuators[1].name", "duplicate actuator name"});
  doc = default_doc();
  doc["plates"][0]["corners_m"].erase(3);
  expect_error(doc, {"plates[0].corners_m", "expected four [x, y] corners"});
  doc = default_doc();
  doc["truss"]["members"][0]["to"] = doc["truss"]["members"][0]["from"];
  expect_error(doc, {"truss.members[0].to", "two different nodes"});
  doc = default_doc();
  doc["actuators"][0]["truss_node"] = "nowhere";
  expect_error(doc, {"actuators[0].truss_node", "no truss node named 'nowhere'"});
  doc = default_doc();
  doc["actuators"][0]["plate"] = "nowhere";
  expect_error(doc, {"actuators[0].plate", "no plate named 'nowhere'"});
  doc = default_doc();
  doc["plates"][0]["divisions"] = "8x28";
  expect_error(doc, {"plates[0].divisions", "two integers"});
  doc = default_doc();
  doc["plate_materials"]["reflector_sandwich"]["face"]["thickness_m"] = -1e-4;
  expect_error(doc, {"face.thickness_m", "must be positive"});
  doc = default_doc();  // a huge direction is still a direction: the unit axis, not a zero one (a free motion)
  doc["mounts"][0]["springs"][0]["axis"] = {1e300, 0.0, 0.0};
  EXPECT_EQ(parse_structure_spec(doc.dump(), "axis.json").mounts[0].springs[0].axis, Eigen::Vector3d::UnitX());
  const std::string bom = "\xEF\xBB\xBF";
  EXPECT_EQ(parse_structure_spec(bom + default_antenna_json(), "bom.json").plates.size(), 5u);
}

// A file above the 16 MB bound is refused by its size before it is read (a 100 MB one took 0.55 GB to read).
TEST(SpecJson, OversizedFileIsRefusedBeforeReading) {
  const auto path = std::filesystem::temp_directory_path() / ("rtb_oversized_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(path);
    out << std::string((16u << 20) + 1, ' ');
  }
  expect_load_error(path, "above the 16 MB bound");
  std::filesystem::remove(path);
}

TEST(SpecJson, MalformedJsonAndMissingFile) {
  EXPECT_THROW(parse_structure_spec("{\"name\": ", "broken.json"), ConfigError);
  try {
    load_structure_spec("/no/such/rtb.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/rtb.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace rtb
