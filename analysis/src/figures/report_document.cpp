#include "urabench/analysis/figures/report_document.hpp"

#include <fmt/format.h>

#include "urabench/analysis/figures/canvas.hpp"

namespace urabench::analysis::figures {
namespace {

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c == '\n' ? ' ' : c;
  }
  return out;
}

// Paths in Markdown links must not break on spaces or parentheses.
std::string md_target(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == ' ') out += "%20";
    else if (c == '(') out += "%28";
    else if (c == ')') out += "%29";
    else out += c;
  }
  return out;
}

constexpr const char* kStyle =
    "body{font-family:Helvetica,Arial,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:1em 0;font-size:14px}th,td{border:1px solid #bbb;padding:3px 8px;"
    "text-align:left}th{background:#eee}figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}"
    "figcaption{font-size:13px;color:#555}pre{background:#f6f6f6;padding:8px;overflow-x:auto;font-size:12px}";

}  // namespace

std::string html_escape(const std::string& s) { return xml_escape(s); }

void ReportDocument::heading(int level, std::string text) {
  blocks_.push_back({Kind::heading, level, std::move(text), {}, {}, {}});
}
void ReportDocument::paragraph(std::string text) { blocks_.push_back({Kind::paragraph, 0, std::move(text), {}, {}, {}}); }
void ReportDocument::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  blocks_.push_back({Kind::table, 0, {}, {}, std::move(header), std::move(rows)});
}
void ReportDocument::image(std::string relative_path, std::string caption) {
  blocks_.push_back({Kind::image, 0, std::move(caption), std::move(relative_path), {}, {}});
}
void ReportDocument::link(std::string relative_path, std::string text) {
  blocks_.push_back({Kind::link, 0, std::move(text), std::move(relative_path), {}, {}});
}
void ReportDocument::preformatted(std::string text) {
  blocks_.push_back({Kind::preformatted, 0, std::move(text), {}, {}, {}});
}

std::string ReportDocument::markdown() const {
  std::string md = fmt::format("# {}\n\n", title_);
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Kind::heading: md += fmt::format("{} {}\n\n", std::string(static_cast<std::size_t>(b.level), '#'), b.text); break;
      case Kind::paragraph: md += b.text + "\n\n"; break;
      case Kind::table: {
        std::string head = "|", rule = "|";
        for (const auto& h : b.header) {
          head += fmt::format(" {} |", md_cell(h));
          rule += "---|";
        }
        md += head + "\n" + rule + "\n";
        for (const auto& row : b.rows) {
          std::string line = "|";
          for (const auto& cell : row) line += fmt::format(" {} |", md_cell(cell));
          md += line + "\n";
        }
        md += "\n";
        break;
      }
      case Kind::image: md += fmt::format("![{}]({})\n\n*{}*\n\n", b.text, md_target(b.target), b.text); break;
      case Kind::link: md += fmt::format("- [{}]({})\n\n", b.text, md_target(b.target)); break;
      case Kind::preformatted: md += fmt::format("```\n{}{}```\n\n", b.text, b.text.ends_with('\n') ? "" : "\n"); break;
    }
  }
  return md;
}

std::string ReportDocument::html() const {
  std::string h = fmt::format("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n"
                              "<style>{1}</style>\n</head>\n<body>\n<h1>{0}</h1>\n",
                              html_escape(title_), kStyle);
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Kind::heading: h += fmt::format("<h{0}>{1}</h{0}>\n", b.level, html_escape(b.text)); break;
      case Kind::paragraph: h += fmt::format("<p>{}</p>\n", html_escape(b.text)); break;
      case Kind::table: {
        h += "<table>\n<tr>";
        for (const auto& c : b.header) h += fmt::format("<th>{}</th>", html_escape(c));
        h += "</tr>\n";
        for (const auto& row : b.rows) {
          h += "<tr>";
          for (const auto& c : row) h += fmt::format("<td>{}</td>", html_escape(c));
          h += "</tr>\n";
        }
        h += "</table>\n";
        break;
      }
      case Kind::image:
        h += fmt::format("<figure><a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a><figcaption>{1}</figcaption></figure>\n",
                         html_escape(b.target), html_escape(b.text));
        break;
      case Kind::link: h += fmt::format("<p><a href=\"{}\">{}</a></p>\n", html_escape(b.target), html_escape(b.text)); break;
      case Kind::preformatted: h += fmt::format("<pre>{}</pre>\n", html_escape(b.text)); break;
    }
  }
  return h + "</body>\n</html>\n";
}

}  // namespace urabench::analysis::figures
