#pragma once
// One document model, rendered as Markdown and as self-contained XHTML, so both say the same.
#include <string>
#include <vector>

#include "plots.hpp"

namespace arcverify::reports {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct Block {
  enum class Kind { heading, paragraph, table, plot, preformatted } kind;
  int level = 2;     // headings
  std::string text;  // heading, paragraph (may hold **bold** and `code`), preformatted
  Table table;
  Plot plot;
};

struct Document {
  std::string title;
  std::string html_name = "report.html";  // where the Markdown says the plots are
  std::vector<Block> blocks;

  void heading(const std::string& text, int level = 2) {
    blocks.push_back({Block::Kind::heading, level, text, {}, {}});
  }
  void paragraph(const std::string& text) {
    blocks.push_back({Block::Kind::paragraph, 0, text, {}, {}});
  }
  void table(Table t) { blocks.push_back({Block::Kind::table, 0, "", std::move(t), {}}); }
  void plot(Plot p) { blocks.push_back({Block::Kind::plot, 0, "", {}, std::move(p)}); }
  void preformatted(const std::string& text) {
    blocks.push_back({Block::Kind::preformatted, 0, text, {}, {}});
  }
};

std::string to_markdown(const Document& d);
std::string to_html(const Document& d);
std::string escape_xml(const std::string& text);

}  // namespace arcverify::reports
