#pragma once
// Access to the committed model fixtures (tests/fixtures/models, made by
// tools/make_test_models.py; see its README for the contract).

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace saferpath::test {

// The two folders of golden models: the random-weight xtiny fixtures and the shipped
// sim-trained models (models/sim, tools/write_sim_golden.py). Paths in a golden.json are
// relative to its root.
inline std::string fixture_root() { return std::string(SAFERPATH_SOURCE_DIR) + "/tests/fixtures/models/"; }
inline std::string sim_model_root() { return std::string(SAFERPATH_SOURCE_DIR) + "/models/sim/"; }

inline std::string model_fixture(const std::string& relative) { return fixture_root() + relative; }

// <root><model>/golden.json.
inline nlohmann::json golden_in(const std::string& root, const std::string& model) {
  std::ifstream in(root + model + "/golden.json");
  return nlohmann::json::parse(in);
}
inline nlohmann::json golden(const std::string& model) { return golden_in(fixture_root(), model); }

// An image under `root` as CV_8UC3 RGB (empty if unreadable).
inline cv::Mat rgb_in(const std::string& root, const std::string& relative) {
  const cv::Mat bgr = cv::imread(root + relative, cv::IMREAD_COLOR);
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}
inline cv::Mat fixture_rgb(const std::string& relative) { return rgb_in(fixture_root(), relative); }

// Every number of a nested JSON array, in row-major order.
inline void flatten(const nlohmann::json& j, std::vector<float>& out) {
  if (j.is_array()) {
    for (const auto& e : j) flatten(e, out);
  } else {
    out.push_back(j.get<float>());
  }
}
inline std::vector<float> flat(const nlohmann::json& j) {
  std::vector<float> out;
  flatten(j, out);
  return out;
}

// A fresh, empty temporary folder named after the running test.
inline std::filesystem::path fresh_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("saferpath_models_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace saferpath::test
