#include "regression/report_rows.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "media/png.hpp"
#include "media/sha256.hpp"
#include "media/thumbnail.hpp"
#include "regression/image_compare.hpp"
#include "util/html.hpp"
#include "util/html_page.hpp"

namespace toptrace::regression {
namespace {

constexpr const char* kEntrySuffixes[] = {".result.png", ".baseline.png", ".result-thumb.png",
                                          ".diff.png", kReportRowSuffix};

std::string image_cell(const std::filesystem::path& folder, const std::string& file,
                       const std::string& caption) {
  if (!std::filesystem::exists(folder / file)) return "<td>(none)</td>";
  return fmt::format("<td><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><br>{1}</td>",
                     html_escape(file), html_escape(caption));
}

}  // namespace

std::string report_stem(const std::string& id) {
  std::string out;
  const auto cut = [&] {
    if (out.size() <= kMaxReportStem) return out;
    std::size_t keep = kMaxReportStem - 17;  // room for "~" and 16 hex digits
    for (std::size_t i = keep - 2; i < keep; ++i)
      if (out[i] == '~') keep = i;  // never inside a "~XX"
    return out.substr(0, keep) + "~" + media::sha256_hex(id).substr(0, 16);
  };
  for (const char c : id) {
    const auto u = static_cast<unsigned char>(c);
    if ((u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') || c == '.' ||
        c == '_' || c == '-') {
      out += c;
    } else {
      out += fmt::format("~{:02X}", u);
    }
  }
  return cut();
}

std::string report_entry_stem(const std::string& file_name) {
  for (const char* suffix : kEntrySuffixes)
    if (file_name.size() > std::strlen(suffix) && file_name.ends_with(suffix))
      return file_name.substr(0, file_name.size() - std::strlen(suffix));
  return {};
}

std::vector<std::string> report_entry_names(const std::string& id) {
  std::vector<std::string> names;
  for (const char* suffix : kEntrySuffixes) names.push_back(report_stem(id) + suffix);
  return names;
}

std::vector<std::pair<std::string, Image>> report_entry_images(const std::string& id,
                                                               const ReportImages& images) {
  const std::string stem = report_stem(id);
  std::vector<std::pair<std::string, Image>> out;
  if (images.result) out.emplace_back(stem + ".result.png", *images.result);
  const Image* baseline = images.baseline_thumbnail ? &*images.baseline_thumbnail : nullptr;
  if (baseline) out.emplace_back(stem + ".baseline.png", *baseline);
  std::optional<Image> small = images.result_thumbnail;
  if (!small && images.result)
    small = media::thumbnail(*images.result, baseline ? std::max(baseline->width, baseline->height)
                                                      : GoldenTolerance{}.thumbnail_side);
  if (!small) return out;
  out.emplace_back(stem + ".result-thumb.png", *small);
  if (baseline && small->width == baseline->width && small->height == baseline->height)
    out.emplace_back(stem + ".diff.png", compare(*baseline, *small, images.diff_threshold).diff);
  return out;
}

void write_report_images(const std::filesystem::path& folder, const std::string& id,
                         const ReportImages& images) {
  for (const auto& [name, image] : report_entry_images(id, images))
    media::write_png(folder / name, image);
}

void remove_report_files(const std::filesystem::path& folder, const std::string& id) {
  std::error_code ec;
  const std::string stem = report_stem(id);
  for (const char* suffix : kEntrySuffixes) std::filesystem::remove(folder / (stem + suffix), ec);
}

void remove_all_report_files(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  std::vector<std::filesystem::path> ours;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (!report_entry_stem(e.path().filename().string()).empty()) ours.push_back(e.path());
  for (const auto& p : ours) std::filesystem::remove(p, ec);
}

std::string row_html(const std::filesystem::path& folder, const ReportRow& row) {
  const std::string stem = report_stem(row.id);
  return fmt::format(
      "<tr class=\"{}\"><th>{}{}</th><td>{}{}</td>{}{}{}{}<td "
      "class=\"msg\">{}</td></tr>\n",
      html_escape(row.status), html_escape(row.id),
      row.source == row.id ? "" : "<br><small>" + html_escape(row.source) + "</small>",
      html_escape(row.status),
      row.check.empty() ? "" : "<br><small>" + html_escape(row.check) + " check</small>",
      image_cell(folder, stem + ".baseline.png", "baseline (thumbnail)"),
      image_cell(folder, stem + ".result-thumb.png", "result (thumbnail)"),
      image_cell(folder, stem + ".diff.png", "diff (red: over the threshold)"),
      image_cell(folder, stem + ".result.png", "result (full size)"), html_escape(row.message));
}

std::string table_html(const std::string& rows_html) {
  return "<table><tr><th>entry</th><th>status</th><th>baseline</th><th>result</th><th>diff</th>"
         "<th>result, full size</th><th>numbers</th></tr>\n" +
         rows_html + "</table>\n";
}

std::string page_html(const std::string& title, const std::string& heading,
                      const std::string& intro_html, const std::string& body_html) {
  return html_page({title, heading,
                    "body{font-family:sans-serif} td,th{border:1px solid #ccc;padding:4px;"
                    "vertical-align:top;text-align:center} td.msg{text-align:left;max-width:28em}"
                    " img{width:320px;image-rendering:pixelated} tr.match th{font-weight:normal}",
                    intro_html + "\n" + body_html});
}

}  // namespace toptrace::regression
