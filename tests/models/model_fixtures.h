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

inline std::string model_fixture(const std::string& relative) {
  return std::string(SAFERPATH_SOURCE_DIR) + "/tests/fixtures/models/" + relative;
}

// <model>/golden.json.
inline nlohmann::json golden(const std::string& model) {
  std::ifstream in(model_fixture(model + "/golden.json"));
  return nlohmann::json::parse(in);
}

// A fixture image as CV_8UC3 RGB (empty if unreadable).
inline cv::Mat fixture_rgb(const std::string& relative) {
  const cv::Mat bgr = cv::imread(model_fixture(relative), cv::IMREAD_COLOR);
  cv::Mat rgb;
  if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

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
