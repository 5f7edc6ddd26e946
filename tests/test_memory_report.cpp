// The memory report: dense-grid formulas, totals, table, JSON and the PNG chart.
#include <catch2/catch.hpp>

#include "TempDir.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/Chart.h"
#include "report/MemoryReport.h"
#include "report/OutputFiles.h"

#if __has_include(<stb_image.h>)
#include <stb_image.h>
#define SVO_TEST_HAVE_STB_IMAGE 1
#elif __has_include(<stb/stb_image.h>)
#include <stb/stb_image.h>
#define SVO_TEST_HAVE_STB_IMAGE 1
#endif

namespace fs = std::filesystem;
using svo::MemoryRow;

namespace {

constexpr std::uint64_t kNoLimit = ~std::uint64_t(0);

std::vector<MemoryRow> sampleRows() {
  MemoryRow a;
  a.scene = "cornell-box";
  a.depth = 6;
  a.pools = {{"fragment list", 1000000, 640000},
             {"node pool", 200000, 150000},
             {"brick pool albedo", 3000000, 2000000}};
  MemoryRow b;
  b.scene = "bunny";
  b.depth = 8;
  b.pools = {{"fragment list", 5000000, 4000000}, {"node pool", 900000, 900000}};
  MemoryRow c;
  c.scene = "sponza";
  c.depth = 11;
  c.measured = false;
  c.note = "fragment list larger than the GPU buffer limit";
  return {a, b, c};
}


std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("dense grid bytes are exact sums over the mip levels", "[cpu][memory]") {
  const svo::DenseFigures d4 = svo::denseGridBytes(4, kNoLimit);
  CHECK(d4.singleMipmappedBytes == 4u * (16 * 16 * 16 + 8 * 8 * 8 + 4 * 4 * 4 + 2 * 2 * 2 + 1));
  CHECK(d4.singleMipmappedBytes == 18724u);
  CHECK(d4.seedLayoutBytes == 6u * 18724u);
  CHECK_FALSE(d4.singleComputedOnly);
  CHECK_FALSE(d4.seedComputedOnly);

  CHECK(svo::mipmappedRgba8Bytes(0) == 4u);
  // 256^3: 4 * (8^9 - 1) / 7.
  CHECK(svo::mipmappedRgba8Bytes(8) == 76695844u);
  CHECK(svo::denseGridBytes(8, kNoLimit).seedLayoutBytes == 460175064u);

  const double r = 1024.0;
  const double approx = 8.0 / 7.0 * 4.0 * r * r * r;
  const svo::DenseFigures d10 = svo::denseGridBytes(10, kNoLimit);
  CHECK(std::abs(double(d10.singleMipmappedBytes) - approx) / approx < 1e-3);
  CHECK(std::abs(double(d10.seedLayoutBytes) - 6.0 * approx) / (6.0 * approx) < 1e-3);

  CHECK_THROWS_AS(svo::denseGridBytes(-1, kNoLimit), std::invalid_argument);
  CHECK_THROWS_AS(svo::denseGridBytes(svo::kMemoryReportMaxDepth + 1, kNoLimit),
                  std::invalid_argument);
}

TEST_CASE("the computed-only flags flip at the allocatable limit", "[cpu][memory]") {
  const std::uint64_t single = 18724;
  const std::uint64_t seed = 6 * single;
  auto d = svo::denseGridBytes(4, seed);
  CHECK_FALSE(d.seedComputedOnly);
  CHECK_FALSE(d.singleComputedOnly);
  d = svo::denseGridBytes(4, seed - 1);
  CHECK(d.seedComputedOnly);
  CHECK_FALSE(d.singleComputedOnly);
  d = svo::denseGridBytes(4, single);
  CHECK(d.seedComputedOnly);
  CHECK_FALSE(d.singleComputedOnly);
  d = svo::denseGridBytes(4, single - 1);
  CHECK(d.seedComputedOnly);
  CHECK(d.singleComputedOnly);
}

TEST_CASE("row totals sum the pools", "[cpu][memory]") {
  const std::vector<MemoryRow> rows = sampleRows();
  CHECK(rows[0].totalAllocated() == 4200000u);
  CHECK(rows[0].totalUsed() == 2790000u);
  CHECK(rows[1].totalAllocated() == 5900000u);
  CHECK(rows[1].totalUsed() == 4900000u);
  CHECK(rows[2].totalAllocated() == 0u);
  CHECK(MemoryRow{}.totalUsed() == 0u);
}

TEST_CASE("the memory table lists every row and marks computed values", "[cpu][memory]") {
  const std::vector<MemoryRow> rows = sampleRows();
  // Limit between dense (a) at depth 8 (438.9 MiB) and dense (b) at depth 8 (73.1 MiB): the
  // depth-11 figures and dense (a) at depth 8 are computed only.
  const std::uint64_t limit = 100ull << 20;
  const std::string table = svo::memoryTable(rows, limit);
  INFO(table);
  for (const char* text : {"cornell-box", "bunny", "sponza", "64^3", "256^3", "2048^3",
                           "fragment list alloc", "node pool used", "brick pool albedo alloc",
                           "dense (a)", "dense (b)", "not measured", "GPU buffer limit"}) {
    CHECK(table.find(text) != std::string::npos);
  }
  // Values: depth 8 dense (a) = 460175064 bytes = 438.857 MiB computed; (b) 73.143 MiB not.
  CHECK(table.find("438.857*") != std::string::npos);
  CHECK(table.find("73.143 ") != std::string::npos);
  CHECK(table.find("73.143*") == std::string::npos);
  CHECK(table.find("* computed by formula only") != std::string::npos);
  // 1000000 bytes = 0.954 MiB in the fragment-list column of the first row.
  CHECK(table.find("0.954") != std::string::npos);

  // Every table line of the body has the header's width (fixed-width columns).
  std::vector<std::string> lines;
  for (std::size_t at = 0, next; at < table.size(); at = next + 1) {
    next = table.find('\n', at);
    lines.push_back(table.substr(at, next - at));
  }
  REQUIRE(lines.size() > 5);
  const std::size_t ruleWidth = lines[2].size();
  CHECK(lines[1].size() <= ruleWidth);
  for (std::size_t i = 3; i < 6; ++i) CHECK(lines[i].size() <= ruleWidth);

  // With no limit, nothing is marked.
  const std::string plain = svo::memoryTable(rows, kNoLimit);
  CHECK(plain.find("438.857*") == std::string::npos);
  CHECK(plain.find("438.857") != std::string::npos);
}

TEST_CASE("the memory JSON parses and holds the byte figures", "[cpu][memory]") {
  const std::vector<MemoryRow> rows = sampleRows();
  const std::uint64_t limit = 100ull << 20;
  const nlohmann::json doc = nlohmann::json::parse(svo::memoryJson(rows, limit));
  CHECK(doc.at("resolution_meaning").get<std::string>().find("2^depth") != std::string::npos);
  CHECK(doc.at("allocatable_bytes").get<std::uint64_t>() == limit);
  CHECK(doc.at("formulas").at("dense_single_mipmapped").is_string());
  CHECK(doc.at("formulas").at("dense_seed_layout").is_string());
  const auto& out = doc.at("rows");
  REQUIRE(out.size() == 3);
  CHECK(out[0].at("scene") == "cornell-box");
  CHECK(out[0].at("resolution").get<int>() == 64);
  CHECK(out[0].at("pools").size() == 3);
  CHECK(out[0].at("pools")[0].at("allocated_bytes").get<std::uint64_t>() == 1000000u);
  CHECK(out[0].at("pools")[0].at("used_bytes").get<std::uint64_t>() == 640000u);
  CHECK(out[0].at("total_allocated_bytes").get<std::uint64_t>() == 4200000u);
  CHECK(out[0].at("total_used_bytes").get<std::uint64_t>() == 2790000u);
  CHECK(out[1].at("dense_single_mipmapped_bytes").get<std::uint64_t>() == 76695844u);
  CHECK(out[1].at("dense_seed_layout_bytes").get<std::uint64_t>() == 460175064u);
  CHECK(out[1].at("dense_seed_layout_computed_only").get<bool>());
  CHECK_FALSE(out[1].at("dense_single_mipmapped_computed_only").get<bool>());
  CHECK(out[1].at("ratio_dense_seed_to_sparse_allocated").get<double>() ==
        Approx(460175064.0 / 5900000.0));
  CHECK_FALSE(out[2].at("measured").get<bool>());
  CHECK(out[2].at("ratio_dense_seed_to_sparse_allocated").is_null());
  CHECK(out[2].at("dense_single_mipmapped_computed_only").get<bool>());
}

TEST_CASE("the bar chart renders text, bars and hatching", "[cpu][memory]") {
  svo::BarChart chart;
  chart.title = "Test";
  chart.series = {{"a", {200, 0, 0}}, {"b", {0, 0, 200}}};
  chart.groups = {{"one", {{1.0, false}, {100.0, true}}}, {"two", {{0.0, false}, {1e5, false}}}};
  chart.width = 400;
  chart.height = 200;
  const svo::RgbImage image = svo::renderBarChart(chart);
  REQUIRE(image.pixels.size() == 400u * 200u * 3u);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < image.pixels.size(); i += 3) {
    colours.insert(std::uint32_t(image.pixels[i]) << 16 | std::uint32_t(image.pixels[i + 1]) << 8 |
                   image.pixels[i + 2]);
  }
  CHECK(colours.count(0xC80000u) == 1);  // series a
  CHECK(colours.count(0x0000C8u) == 1);  // series b, solid and hatch stripes
  CHECK(colours.count(0xAAAAECu) == 1);  // the hatched bar's lighter fill
  CHECK(colours.count(0x000000u) == 1);  // text

  CHECK(svo::textWidth("") == 0);
  CHECK(svo::textWidth("ab", 2) == 22);
}

TEST_CASE("the memory chart PNG is written and not uniform", "[cpu][memory]") {
  const svo::test::TempDir dir("svo-test-memory-report");
  const fs::path png = dir.path / "memory.png";
  svo::writeMemoryChart(png, sampleRows(), 100ull << 20);
  REQUIRE(fs::exists(png));
  const std::string bytes = readAll(png);
  REQUIRE(bytes.size() > 1000);
  CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
#ifdef SVO_TEST_HAVE_STB_IMAGE
  int w = 0;
  int h = 0;
  int n = 0;
  stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                        int(bytes.size()), &w, &h, &n, 3);
  REQUIRE(data != nullptr);
  CHECK(w == 1000);
  CHECK(h == 500);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i < std::size_t(w) * std::size_t(h) * 3; i += 3) {
    colours.insert(std::uint32_t(data[i]) << 16 | std::uint32_t(data[i + 1]) << 8 | data[i + 2]);
  }
  stbi_image_free(data);
  CHECK(colours.size() >= 3);
#else
  // IHDR width and height, big-endian, right after the signature and the chunk header.
  const auto be32 = [&](std::size_t at) {
    return std::uint32_t(std::uint8_t(bytes[at])) << 24 |
           std::uint32_t(std::uint8_t(bytes[at + 1])) << 16 |
           std::uint32_t(std::uint8_t(bytes[at + 2])) << 8 |
           std::uint32_t(std::uint8_t(bytes[at + 3]));
  };
  CHECK(be32(16) == 1000u);
  CHECK(be32(20) == 500u);
#endif
  fs::remove(png);
}

TEST_CASE("an unwritable chart path throws OutputError and leaves no file", "[cpu][memory]") {
  const fs::path png = "/proc/nonexistent/x.png";
  try {
    svo::writeMemoryChart(png, sampleRows(), kNoLimit);
    FAIL("no OutputError thrown");
  } catch (const svo::OutputError& e) {
    CHECK(std::string(e.what()).find(png.string()) != std::string::npos);
  }
  std::error_code ec;
  CHECK_FALSE(fs::exists(png, ec));
}
