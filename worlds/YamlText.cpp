#include "worlds/YamlText.hpp"

#include <libfyaml.h>

#include <algorithm>
#include <memory>
#include <utility>

#include "worlds/InputText.hpp"
#include "worlds/ScenarioError.hpp"

// What yaml-cpp 0.7 does wrong on `[a],` (and on `&a,`, `"a",`, `... ,`, `--- &a,`, a JSON
// object followed by ','): its scanner turns a ',' into a FLOW_ENTRY token even outside a flow
// collection. After the complete node `[a]`, SingleDocParser::HandleDocument ends the document
// without checking that the document really ends there, and YAML::LoadAll asks for the next
// document while tokens remain. That document's HandleNode sees FLOW_ENTRY, which starts no
// node, falls through to "emit a null node" WITHOUT consuming the token, and returns. So every
// round of LoadAll's `while (true)` appends one more null document and never advances:
// memory grows until std::bad_alloc (3.8 GB after 14 s here) or a time limit kills it. Upstream
// fixed it after 0.7 (2024: stop at a null root; 2026: stop when a document consumed no token),
// Debian 12 ships 0.7.0. Here such text never reaches yaml-cpp (libfyaml rejects it: "missing
// document start"), and yaml-cpp is only ever asked for one document (YAML::Load), so the loop
// cannot run.

namespace slungsim {
namespace {

const std::string_view kBom = "\xEF\xBB\xBF";

std::string lineColumn(std::size_t line0, std::size_t column0) {
  return std::to_string(line0 + 1) + ":" + std::to_string(column0 + 1);
}

[[noreturn]] void fail(const YamlOrigin& origin, std::size_t line0, std::size_t column0,
                       const std::string& message) {
  if (origin.isValue()) {
    throw ScenarioError(origin.name, origin.key,
                        message + " (at " + lineColumn(line0, column0) + " of the value)");
  }
  throw ScenarioError(positionText(origin.name, line0, column0), "", message);
}

/// 0-based line and column (in bytes) of byte `offset`.
std::pair<std::size_t, std::size_t> positionOf(std::string_view text, std::size_t offset) {
  const std::size_t line = std::count(text.begin(), text.begin() + offset, '\n');
  const std::size_t line_start =
      offset == 0 ? std::string_view::npos : text.rfind('\n', offset - 1);
  return {line, line_start == std::string_view::npos ? offset : offset - line_start - 1};
}

[[noreturn]] void failAt(std::string_view text, std::size_t offset, const YamlOrigin& origin,
                         const std::string& message) {
  const auto [line0, column0] = positionOf(text, offset);
  fail(origin, line0, column0, message);
}

void checkBytes(std::string_view text, const YamlOrigin& origin) {
  const std::string what = origin.isValue() ? "the value" : "the file";
  if (text.size() > YamlText::kMaxBytes) {
    failAt(text, YamlText::kMaxBytes, origin,
           what + " is longer than " + std::to_string(YamlText::kMaxBytes) + " bytes (" +
               std::to_string(text.size()) + "); " + origin.kinds + " are smaller");
  }
  if (const std::size_t bad = firstInvalidUtf8(text); bad != std::string_view::npos) {
    failAt(text, bad, origin,
           what + " is not valid UTF-8 (byte " + printable(text.substr(bad, 1)) + ")");
  }
  if (const std::size_t control = firstControlCharacter(text); control != std::string_view::npos) {
    failAt(text, control, origin,
           "control character " + printable(text.substr(control, 1)) + " is not allowed in YAML");
  }
  const std::size_t bom = text.find(kBom, origin.isValue() ? 0 : 1);
  if (bom != std::string_view::npos) {
    failAt(text, bom, origin,
           origin.isValue() ? "byte-order mark (U+FEFF) in the value"
                            : "byte-order mark (U+FEFF) inside the file; only the first "
                              "character may be one");
  }
}

struct ParserDeleter {
  void operator()(fy_parser* p) const { fy_parser_destroy(p); }
};
struct DiagDeleter {
  void operator()(fy_diag* d) const { fy_diag_destroy(d); }
};
/// An event owns nothing but must go back to its parser.
struct Event {
  fy_parser* parser;
  fy_event* event;
  ~Event() { fy_parser_event_free(parser, event); }
};

void discard(fy_diag*, void*, const char*, size_t) {}  // errors are collected, not printed

/// The first error libfyaml collected, as a positioned "YAML syntax error".
[[noreturn]] void failSyntax(std::string_view text, fy_diag* diag, const YamlOrigin& origin) {
  void* iterator = nullptr;
  while (const fy_diag_error* e = fy_diag_errors_iterate(diag, &iterator)) {
    if (e->type < FYET_ERROR) continue;
    const std::size_t line0 = e->line > 0 ? static_cast<std::size_t>(e->line - 1) : 0;
    const std::size_t column0 = e->column > 0 ? static_cast<std::size_t>(e->column - 1) : 0;
    std::string message =
        std::string(origin.isValue() ? "value is not valid YAML: " : "YAML syntax error: ") +
        (e->msg ? e->msg : "invalid YAML");
    // The typo that made yaml-cpp run out of memory: say what the mark points at.
    std::size_t line_start = 0;
    for (std::size_t l = 0; l < line0 && line_start != std::string_view::npos; ++l) {
      line_start = text.find('\n', line_start);
      if (line_start != std::string_view::npos) ++line_start;
    }
    if (line_start != std::string_view::npos && line_start + column0 < text.size() &&
        text[line_start + column0] == ',') {
      message += " at ','";
    }
    fail(origin, line0, column0, message);
  }
  fail(origin, 0, 0, origin.isValue() ? "value is not valid YAML" : "YAML syntax error");
}

/// A diagnostics sink that collects libfyaml's errors instead of printing them.
std::unique_ptr<fy_diag, DiagDeleter> collectingDiag() {
  fy_diag_cfg diag_cfg;
  fy_diag_cfg_default(&diag_cfg);
  diag_cfg.fp = nullptr;
  diag_cfg.output_fn = discard;
  diag_cfg.colorize = false;
  std::unique_ptr<fy_diag, DiagDeleter> diag(fy_diag_create(&diag_cfg));
  if (!diag) throw std::bad_alloc();
  fy_diag_set_collect_errors(diag.get(), true);
  return diag;
}

/// A quiet parser over `text` that reports to `diag`.
std::unique_ptr<fy_parser, ParserDeleter> parserOver(std::string_view text, fy_diag* diag) {
  fy_parse_cfg cfg{};
  // Sloppy flow indentation: a flow list continued on a line indented no deeper than its key
  // ("position_m: [1\n  , 2, 3]") is outside YAML 1.2 but yaml-cpp took it, and so do we.
  cfg.flags = static_cast<fy_parse_cfg_flags>(FYPCF_QUIET | FYPCF_COLLECT_DIAG |
                                              FYPCF_SLOPPY_FLOW_INDENTATION);
  cfg.diag = diag;
  std::unique_ptr<fy_parser, ParserDeleter> parser(fy_parser_create(&cfg));
  if (!parser || fy_parser_set_string(parser.get(), text.data(), text.size()) != 0) {
    throw std::bad_alloc();
  }
  return parser;
}

/// Counts documents, nesting and nodes over the event stream, refusing what is too deep, too
/// big or tagged, and notes where the second document's root starts.
class EventCounter {
 public:
  explicit EventCounter(const YamlOrigin& origin) : origin_(origin) {}

  void onEvent(fy_event* raw) {
    const fy_mark* mark = fy_event_start_mark(raw);
    const std::size_t line0 = mark ? static_cast<std::size_t>(mark->line) : 0;
    const std::size_t column0 = mark ? static_cast<std::size_t>(mark->column) : 0;
    if (!startsNode(raw->type, line0, column0)) return;
    onNode(raw, mark, line0, column0);
  }
  /// What the events showed; call once, after the last event.
  YamlText take() { return std::move(result_); }

 private:
  /// Tracks documents and depth; whether the event is a node (a collection's start, a scalar
  /// or an alias).
  bool startsNode(fy_event_type type, std::size_t line0, std::size_t column0) {
    switch (type) {
      case FYET_DOCUMENT_START:
        if (++result_.documents == 2) {
          result_.second_line0 = static_cast<int>(line0);
          result_.second_column0 = static_cast<int>(column0);
          awaiting_second_root_ = true;
        }
        return false;
      case FYET_MAPPING_START:
      case FYET_SEQUENCE_START:
        if (++depth_ > YamlText::kMaxDepth) {
          fail(origin_, line0, column0,
               "lists and mappings nested deeper than " + std::to_string(YamlText::kMaxDepth) +
                   " levels");
        }
        return true;
      case FYET_MAPPING_END:
      case FYET_SEQUENCE_END:
        --depth_;
        return false;
      case FYET_SCALAR:
      case FYET_ALIAS:
        return true;
      default:
        return false;
    }
  }

  /// A node: no tag, not one too many; the second document's root, if awaited.
  void onNode(fy_event* raw, const fy_mark* mark, std::size_t line0, std::size_t column0) {
    if (fy_token* tag = fy_event_get_tag_token(raw)) {
      const fy_mark* at = fy_token_start_mark(tag);
      fail(origin_, at ? at->line : line0, at ? at->column : column0,
           "YAML tags ('!') are not used in " + origin_.kinds);
    }
    if (++nodes_ > YamlText::kMaxNodes) {
      fail(origin_, line0, column0,
           "more than " + std::to_string(YamlText::kMaxNodes) + " YAML nodes; " + origin_.kinds +
               " are smaller");
    }
    if (awaiting_second_root_ && mark) {
      result_.second_line0 = mark->line;
      result_.second_column0 = mark->column;
    }
    awaiting_second_root_ = false;
  }

  const YamlOrigin& origin_;
  YamlText result_;
  int depth_ = 0;
  std::size_t nodes_ = 0;
  bool awaiting_second_root_ = false;
};

/// Runs libfyaml over the whole text (checks 3 of the header); returns the document count and
/// where the second document starts.
YamlText scan(std::string_view text, const YamlOrigin& origin) {
  const std::unique_ptr<fy_diag, DiagDeleter> diag = collectingDiag();
  const std::unique_ptr<fy_parser, ParserDeleter> parser = parserOver(text, diag.get());
  EventCounter counter(origin);
  while (fy_event* raw = fy_parser_parse(parser.get())) {
    const Event event{parser.get(), raw};
    counter.onEvent(raw);
  }
  if (fy_parser_get_stream_error(parser.get())) failSyntax(text, diag.get(), origin);
  return counter.take();
}

}  // namespace

YamlText parseYamlText(std::string_view text, const YamlOrigin& origin) {
  checkBytes(text, origin);
  YamlText result = scan(text, origin);
  if (result.documents != 1) return result;
  try {
    result.root = YAML::Load(std::string(text));  // one document pass; never LoadAll
  } catch (const YAML::Exception& e) {
    // Valid YAML (libfyaml parsed it) that yaml-cpp does not take.
    fail(origin, e.mark.line >= 0 ? e.mark.line : 0, e.mark.column >= 0 ? e.mark.column : 0,
         std::string(origin.isValue() ? "value is not valid YAML: " : "YAML syntax error: ") +
             e.msg);
  }
  return result;
}

}  // namespace slungsim
