#pragma once
// A small document model (headings, paragraphs, tables, images, links, preformatted text) rendered
// both to Markdown and to a self-contained HTML page (inline CSS, relative links, no scripts), so
// the run report opens from disk with no network.
#include <string>
#include <vector>

namespace urabench::analysis::figures {

class ReportDocument {
 public:
  explicit ReportDocument(std::string title) : title_(std::move(title)) {}

  void heading(int level, std::string text);  // level 2 or 3 (the title is level 1)
  void paragraph(std::string text);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  void image(std::string relative_path, std::string caption);
  void link(std::string relative_path, std::string text);  // one line with a link
  void preformatted(std::string text);

  std::string markdown() const;
  std::string html() const;

 private:
  enum class Kind { heading, paragraph, table, image, link, preformatted };
  struct Block {
    Kind kind;
    int level = 0;
    std::string text, target;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
  };
  std::string title_;
  std::vector<Block> blocks_;
};

// Escapes &, <, >, " for HTML.
std::string html_escape(const std::string& s);

}  // namespace urabench::analysis::figures
