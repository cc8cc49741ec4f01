// Hand model tests: presets, validation and JSON.

#include "grasp/reach/hand.hpp"
#include "grasp/io/hand_json.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace grasp {
namespace {

// ---------------------------------------------------------------------------
// Hand presets and JSON.

void expect_same_hand(const HandModel& a, const HandModel& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.min_fingers, b.min_fingers);
  EXPECT_EQ(a.max_fingers, b.max_fingers);
  EXPECT_EQ(a.finger_radius, b.finger_radius);
  EXPECT_EQ(a.finger_length, b.finger_length);
  EXPECT_EQ(a.aperture, b.aperture);
  EXPECT_EQ(a.clearance, b.clearance);
  EXPECT_EQ(a.has_palm, b.has_palm);
  EXPECT_EQ(a.palm_radius, b.palm_radius);
  EXPECT_EQ(a.palm_thickness, b.palm_thickness);
  EXPECT_EQ(a.palm_offset, b.palm_offset);
  EXPECT_EQ(a.max_finger_force, b.max_finger_force);
  EXPECT_EQ(a.contact_radius, b.contact_radius);
  EXPECT_EQ(a.tcp_to_flange, b.tcp_to_flange);
  EXPECT_EQ(a.pregrasp_distance, b.pregrasp_distance);
  EXPECT_EQ(a.retreat_distance, b.retreat_distance);
  EXPECT_EQ(a.pregrasp_opening_margin, b.pregrasp_opening_margin);
}

TEST(HandPresets, HaveTheDocumentedValues) {
  const HandModel t = hand_preset("fingertips");
  EXPECT_EQ(t.min_fingers, 3);
  EXPECT_EQ(t.max_fingers, 5);
  EXPECT_EQ(t.finger_radius, 0.008);
  EXPECT_EQ(t.finger_length, 0.08);
  EXPECT_EQ(t.aperture, 0.15);
  EXPECT_TRUE(t.has_palm);
  EXPECT_EQ(t.palm_radius, 0.04);
  EXPECT_EQ(t.palm_thickness, 0.01);
  EXPECT_EQ(t.palm_offset, 0.11);
  EXPECT_EQ(t.max_finger_force, 40.0);
  EXPECT_EQ(t.contact_radius, 0.0);
  const HandModel p = hand_preset("fingertips-2");
  EXPECT_EQ(p.min_fingers, 2);
  EXPECT_EQ(p.max_fingers, 2);
  EXPECT_EQ(p.finger_radius, 0.006);
  EXPECT_EQ(p.finger_length, 0.05);
  EXPECT_EQ(p.aperture, 0.085);
  EXPECT_TRUE(p.has_palm);
  EXPECT_EQ(p.palm_radius, 0.03);
  EXPECT_EQ(p.palm_thickness, 0.01);
  EXPECT_EQ(p.palm_offset, 0.07);
  EXPECT_EQ(p.max_finger_force, 70.0);
  EXPECT_EQ(p.contact_radius, 0.005);
  // The flange at the back face of the palm; the same pre-grasp and retreat.
  EXPECT_DOUBLE_EQ(t.tcp_to_flange, 0.115);
  EXPECT_DOUBLE_EQ(p.tcp_to_flange, 0.075);
  for (const HandModel* h : {&t, &p}) {
    EXPECT_EQ(h->pregrasp_distance, 0.05);
    EXPECT_EQ(h->retreat_distance, 0.05);
    EXPECT_EQ(h->pregrasp_opening_margin, 0.01);
  }
  for (const std::string& n : hand_preset_names()) {
    const HandModel h = hand_preset(n);
    EXPECT_EQ(h.name, n);
    EXPECT_NO_THROW(validate_hand(h, n));
    // The palm's lower face lies beyond the finger bases when the fingers point
    // along the palm axis.
    EXPECT_GT(h.palm_offset - h.palm_thickness / 2, h.finger_radius + h.clearance + h.finger_length)
        << n;
  }
  EXPECT_THROW(hand_preset("four-finger"), std::invalid_argument);  // a URDF hand: load_hand
}

TEST(HandJson, PresetsRoundTripThroughTheFilesInHands) {
#ifndef GRASP_SOURCE_DIR
  GTEST_SKIP() << "GRASP_SOURCE_DIR is not defined";
#else
  const std::filesystem::path dir = std::filesystem::path(GRASP_SOURCE_DIR) / "hands";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  for (const std::string& n : hand_preset_names()) {
    const std::filesystem::path file = dir / (n + ".json");
    ASSERT_TRUE(std::filesystem::is_regular_file(file)) << file;
    expect_same_hand(load_hand(file.string()), hand_preset(n), file.string());
  }
  // And every file there is a preset of its stem's name.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    // Fingertip-model files; URDF hands have NAME.urdf and NAME.grasp.json.
    if (e.path().extension() != ".json" || e.path().stem().extension() == ".grasp") continue;
    ++files;
    const std::string stem = e.path().stem().string();
    HandModel preset;
    ASSERT_NO_THROW(preset = hand_preset(stem)) << e.path() << " is not a preset";
    expect_same_hand(load_hand(e.path().string()), preset, e.path().string());
  }
  EXPECT_EQ(files, static_cast<int>(hand_preset_names().size()));
#endif
}

TEST(HandJson, WritesWhatItReads) {
  for (const std::string& n : hand_preset_names()) {
    const HandModel h = hand_preset(n);
    expect_same_hand(parse_hand_json(hand_to_json(h), n), h, n);
  }
  HandModel odd;
  odd.has_palm = true;
  odd.name = "odd \"quoted\" name";
  odd.finger_radius = 0.1 + 0.2;  // not a short decimal
  odd.palm_offset = 1.0 / 3.0;
  odd.max_finger_force = 1.0 / 7.0;
  odd.contact_radius = 0.1 / 3.0;
  expect_same_hand(parse_hand_json(hand_to_json(odd), "odd"), odd, "odd");
}

TEST(HandJson, MissingFieldsKeepDefaultsAndUnknownKeysAreRefused) {
  const HandModel d;
  const HandModel h = parse_hand_json(R"({"finger_radius": 0.01})", "h.json");
  EXPECT_EQ(h.finger_radius, 0.01);
  HandModel want = d;
  want.finger_radius = 0.01;
  expect_same_hand(h, want, "h.json");
  // Without tcp_to_flange the flange is the palm's back face, wherever the palm is.
  const HandModel palm = parse_hand_json(R"({"palm_offset": 0.2, "palm_thickness": 0.02})", "p");
  EXPECT_DOUBLE_EQ(palm.tcp_to_flange, 0.21);
  EXPECT_EQ(parse_hand_json(R"({"tcp_to_flange": 0.3})", "f").tcp_to_flange, 0.3);
}

void expect_invalid(const std::string& text, const std::string& field) {
  try {
    parse_hand_json(text, "h.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("h.json: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << "wanted '" << field << "' in: " << msg;
  }
}

TEST(HandJson, InvalidFieldsAreNamed) {
  expect_invalid(R"({"finger_radius": -0.01})", "finger_radius: must be a positive");
  expect_invalid(R"({"finger_radius": 0})", "finger_radius:");
  expect_invalid(R"({"finger_length": "long"})", "finger_length: must be a number");
  expect_invalid(R"({"aperture": null})", "aperture: must be a number");
  expect_invalid(R"({"clearance": 0})", "clearance:");
  expect_invalid(R"({"clearance": 0.02, "finger_radius": 0.01})", "clearance: must not exceed");
  expect_invalid(R"({"palm_radius": -1})", "palm_radius:");
  expect_invalid(R"({"palm_thickness": 0})", "palm_thickness:");
  expect_invalid(R"({"palm_offset": -0.1})", "palm_offset:");
  expect_invalid(R"({"max_finger_force": 0})", "max_finger_force: must be a positive");
  expect_invalid(R"({"max_finger_force": "strong"})", "max_finger_force: must be a number");
  expect_invalid(R"({"contact_radius": -0.001})", "contact_radius: must be in [0, finger_radius]");
  expect_invalid(R"({"contact_radius": 0.02, "finger_radius": 0.01})", "contact_radius:");
  expect_invalid(R"({"tcp_to_flange": 0})", "tcp_to_flange: must be a positive");
  expect_invalid(R"({"pregrasp_distance": -0.01})",
                 "pregrasp_distance: must be a length in [0, 10] metres");
  expect_invalid(R"({"retreat_distance": "far"})", "retreat_distance: must be a number");
  expect_invalid(R"({"pregrasp_opening_margin": -1})", "pregrasp_opening_margin:");
  // Lengths past 10 m (a file in millimetres) and absurd forces are refused too.
  expect_invalid(R"({"finger_length": 80})",
                 "finger_length: must be a positive length in metres, at most 10");
  expect_invalid(R"({"aperture": 1e300})", "aperture: must be a positive length");
  expect_invalid(R"({"max_finger_force": 1e9})",
                 "max_finger_force: must be a positive force in newtons, at most 1e6");
  expect_invalid(R"({"min_fingers": 3, "max_fingers": 9})",
                 "max_fingers: must be in min_fingers..5 (3..5), got 9; lower it to 5 or less");
  expect_invalid(R"({"min_fingers": 1})", "min_fingers: must be in 2..5");
  expect_invalid(R"({"min_fingers": 6, "max_fingers": 6})", "min_fingers:");
  expect_invalid(R"({"min_fingers": 3.5})", "min_fingers: must be an integer");
  expect_invalid(R"({"min_fingers": 4, "max_fingers": 3})", "max_fingers:");
  expect_invalid(R"({"max_fingers": 6})", "max_fingers:");
  expect_invalid(R"({"has_palm": "yes"})", "has_palm: must be true or false");
  expect_invalid(R"({"name": 3})", "name: must be a string");
  expect_invalid(R"({"name": ""})", "name:");
  expect_invalid(R"([1, 2])", "must be a JSON object");
  expect_invalid(R"({"finger_radius": 0.01,})", "not valid JSON");
  expect_invalid(R"({"finger_radus": 0.01})",
                 "finger_radus: not a hand field; did you mean finger_radius?");
  expect_invalid(R"({"colour": "red"})", "colour: not a hand field (the fields are");
  expect_invalid(R"({})", "an empty hand file");
}

TEST(HandJson, LoadHandTakesPresetNamesAndFilePaths) {
  expect_same_hand(load_hand("fingertips-2"), hand_preset("fingertips-2"), "by name");
  const HandModel jaw = load_hand("parallel-jaw");  // the URDF hand
  ASSERT_TRUE(jaw.kinematic);
  EXPECT_EQ(jaw.min_fingers, 2);
  EXPECT_EQ(jaw.kinematic->urdf_path, "hands/parallel-jaw.urdf");
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("hand_test_" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(file);
    out << R"({"name": "mine", "min_fingers": 3, "max_fingers": 3, "aperture": 0.1})";
  }
  const HandModel h = load_hand(file.string());
  EXPECT_EQ(h.name, "mine");
  EXPECT_EQ(h.min_fingers, 3);
  EXPECT_EQ(h.aperture, 0.1);
  {
    std::ofstream out(file);
    out << R"({"aperture": -0.1})";
  }
  try {
    load_hand(file.string());
    ADD_FAILURE() << "accepted a negative aperture";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": aperture:"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(file);
  try {
    load_hand("no-such-hand");
    ADD_FAILURE() << "accepted an unknown hand";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no-such-hand"), std::string::npos) << msg;
    for (const std::string& n : hand_preset_names())
      EXPECT_NE(msg.find(n), std::string::npos) << msg;
  }
  EXPECT_THROW(load_hand(std::filesystem::temp_directory_path().string()), std::invalid_argument);
}

TEST(HandJson, RejectionNames) {
  EXPECT_STREQ(to_string(Rejection::kNone), "none");
  EXPECT_STREQ(to_string(Rejection::kOutOfSpan), "out_of_span");
  EXPECT_STREQ(to_string(Rejection::kFingerHitsObject), "finger_hits_object");
  EXPECT_STREQ(to_string(Rejection::kFingersCollide), "fingers_collide");
  EXPECT_STREQ(to_string(Rejection::kPalmHitsObject), "palm_hits_object");
  EXPECT_STREQ(to_string(Rejection::kTipCutsSurface), "tip_cuts_surface");
}

}  // namespace
}  // namespace grasp
