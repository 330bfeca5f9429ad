#pragma once
// One document model, rendered as Markdown and as self-contained XHTML, so both say the same.
#include <string>
#include <vector>

#include "plots.hpp"

namespace arcverify::reports {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Optional, in HTML only: an anchor per row (its id; empty for none), and per row and cell an
  // in-page target the cell links to ("#id"; empty for none). Missing entries mean none.
  std::vector<std::string> row_ids = {};
  std::vector<std::vector<std::string>> links = {};
};

// An anchor made from any text: letters, digits, '-', '_' and '.' kept, every other byte as
// "-XX" (hex), so that two names never share one and the id is valid XML.
std::string anchor_id(const std::string& prefix, const std::string& text);
// "#" and that anchor: an in-page link to it.
std::string anchor_link(const std::string& prefix, const std::string& text);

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

// Both have a table of contents, before the first heading, of the level-2 and level-3 headings;
// in HTML every
// heading has an id (from its text, made unique) that the contents link to.
std::string to_markdown(const Document& d);
std::string to_html(const Document& d);
std::string escape_xml(const std::string& text);

}  // namespace arcverify::reports
