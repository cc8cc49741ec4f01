#include "grasp/io/json_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace grasp {
namespace {

using nlohmann::json;

void expect_invalid(const std::string& text, const std::string& needle) {
  try {
    parse_solve_problem(parse_json_text(text, "p.json"), "p.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("p.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << "wanted '" << needle << "' in: " << msg;
  }
}

const char* kGood = R"({"contacts": [{"position": [1,0,0]}, {"position": [-1,0,0], "mu": 0.7}],
                        "load": {"force": [0,0,1]}, "mu": 0.3, "extra": "ignored"})";

TEST(JsonIo, ReadsDefaultsAndOverrides) {
  const SolveProblem p = parse_solve_problem(parse_json_text(kGood, "p.json"), "p.json");
  ASSERT_EQ(p.contacts.size(), 2u);
  EXPECT_EQ(p.contacts[0].mu, 0.3);
  EXPECT_EQ(p.contacts[1].mu, 0.7);
  EXPECT_FALSE(p.contacts[0].has_normal());
  EXPECT_EQ(p.load.p_OP, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.load.couple_O, Eigen::Vector3d::Zero());
}

TEST(JsonIo, RejectsEachBadInputNamingTheField) {
  expect_invalid("{", "not valid JSON");
  expect_invalid("[]", "must be a JSON object");
  expect_invalid(R"({"load": {"force": [0,0,1]}, "mu": 1})", "contacts: missing");
  expect_invalid(R"({"contacts": {}, "load": {"force": [0,0,1]}, "mu": 1})",
                 "contacts: must be an array");
  expect_invalid(R"({"contacts": [{"position": [1,0,0]}], "load": {"force": [0,0,1]}, "mu": 1})",
                 "at least 2");
  expect_invalid(R"({"contacts": [{"position": [1,0,0]}, {"position": [2,0,0]}], "mu": 1})",
                 "load: missing");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0]}, {"position": [2,0,0]}], "load": {}, "mu": 1})",
      "load.force: missing");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0]}, {"position": [2,0]}], "load": {"force": [0,0,1]}, "mu": 1})",
      "contacts[1].position: must be an array of 3");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0]}, {"position": [2,"x",0]}], "load": {"force": [0,0,1]}, "mu": 1})",
      "contacts[1].position[1]: must be a number");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0]}, {"position": [2,0,0]}], "load": {"force": [0,0,1]}})",
      "contacts[0].mu: missing");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0]}, {"position": [2,0,0], "mu": 0}], "load": {"force": [0,0,1]}, "mu": 1})",
      "contacts[1].mu: must be > 0");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0]}, {"position": [2,0,0]}], "load": {"force": [0,0,1]}, "mu": -1})",
      "mu: must be > 0");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0], "normal": [0,0,0]}, {"position": [2,0,0]}], "load": {"force": [0,0,1]}, "mu": 1})",
      "contacts[0].normal: has zero length");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0]}, {"position": [1,0,0]}], "load": {"force": [0,0,1]}, "mu": 1})",
      "contacts[1].position: coincides");
  expect_invalid(
      R"({"contacts": [{"position": [1,0,0]}, {"position": [2,0,0]}], "load": {"force": [0,0,1e999]}, "mu": 1})",
      "number overflow parsing '1e999'");
  expect_invalid(
      R"({"contacts": [{"normal": [1,0,0]}, {"position": [2,0,0]}], "load": {"force": [0,0,1]}, "mu": 1})",
      "contacts[0].position: missing");
}

TEST(JsonIo, NonFiniteNumbersBecomeNull) {
  EXPECT_TRUE(num_json(kNaN).is_null());
  EXPECT_TRUE(num_json(std::numeric_limits<double>::infinity()).is_null());
  EXPECT_EQ(num_json(-0.0).dump(), "0.0");
}

}  // namespace
}  // namespace grasp
