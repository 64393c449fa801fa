// docs/scene-format.md's key tables are the key table's own (SceneKeys::markdown): each
// section's block between "<!-- keys: SECTION -->" and "<!-- end keys -->" must equal the
// generated one, so a key's documented type, default, range, flag and help cannot drift.
// FOCAL_UPDATE_DOCS=1 rewrites the blocks in place instead of failing.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <focal/scene/scene_keys.h>

namespace focal {
namespace {

const std::filesystem::path k_doc = std::filesystem::path(FOCAL_SOURCE_DIR) / "docs" / "scene-format.md";

/// The block of `section` in `text`, markers included; npos start when absent.
std::pair<std::size_t, std::size_t> block(const std::string& text, const std::string& section) {
  const std::size_t start = text.find("<!-- keys: " + section + " -->\n");
  if (start == std::string::npos) return {std::string::npos, 0};
  const std::string end_marker = "<!-- end keys -->\n";
  const std::size_t end = text.find(end_marker, start);
  return {start, end == std::string::npos ? std::string::npos : end + end_marker.size() - start};
}

TEST(SceneFormatDoc, ListsEveryKeyAsTheTableDoes) {
  std::ifstream in(k_doc);
  ASSERT_TRUE(in) << k_doc;
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  const std::string generated = SceneKeys::builtin().markdown();
  const bool update = std::getenv("FOCAL_UPDATE_DOCS") != nullptr;
  auto blocks = SceneKeys::builtin().sections();
  blocks.emplace_back("exclusive");
  for (const std::string& section : blocks) {
    SCOPED_TRACE(section);
    const auto [g_start, g_len] = block(generated, section);
    ASSERT_NE(g_start, std::string::npos);
    const std::string expected = generated.substr(g_start, g_len);
    const auto [d_start, d_len] = block(doc, section);
    ASSERT_NE(d_start, std::string::npos) << k_doc << " has no \"<!-- keys: " << section << " -->\" block";
    ASSERT_NE(d_len, std::string::npos) << "an unterminated block";
    if (update) {
      doc.replace(d_start, d_len, expected);
      continue;
    }
    EXPECT_EQ(doc.substr(d_start, d_len), expected)
        << "docs/scene-format.md is out of date: FOCAL_UPDATE_DOCS=1 ctest -R SceneFormatDoc rewrites it";
  }
  if (update) std::ofstream(k_doc, std::ios::binary | std::ios::trunc) << doc;
}

} // namespace
} // namespace focal
