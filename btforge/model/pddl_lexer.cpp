#include "btforge/model/pddl_lexer.hpp"

#include <algorithm>
#include <cstring>
#include <new>
#include <optional>

#include "btforge/bt/tree_parse.hpp"
#include "btforge/io/text.hpp"

namespace btforge::model::pddl {

std::string shown(const std::string& token, bool quoted) {
  // Cut here, at a character boundary, so shown_token never splits a UTF-8 sequence or an escape.
  std::string clean;
  const std::size_t taken = io::escape_bytes(token, false, bt::kMaxShownToken, clean);
  std::string out = bt::shown_token(clean, quoted);
  if (taken < token.size()) out.insert(out.size() - (quoted ? 1 : 0), "...");
  return out;
}

namespace detail {

SourceLoc TreeData::loc_at(std::uint32_t pos) const {
  // Lines count the '\n' before `pos`, columns its bytes after the last one (a byte order mark
  // does not count), as the lexer counted them when it kept a line and a column per token.
  const auto nl = std::lower_bound(newlines.begin(), newlines.end(), pos);
  const std::uint32_t line_start = nl == newlines.begin() ? start : *(nl - 1) + 1;
  return SourceLoc{file, static_cast<int>(nl - newlines.begin()) + 1, static_cast<int>(pos - line_start) + 1};
}

TreeData::~TreeData() {
  // SExpr is trivially destructible: the storage goes back as it came.
  if (slots) ::operator delete (static_cast<void*>(slots), std::align_val_t{kWindowBytes});
}

}  // namespace detail

namespace {

// std::isspace and std::tolower of the "C" locale (btforge never sets another), inlined: the
// lexer asks them once per byte.
bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

// The end of the atom that starts at text[i]. A '?' inside a name starts a variable:
// "(aircraft?a)" is (aircraft ?a), as IPC files write.
std::size_t atom_end(const char* text, std::size_t i, std::size_t n) {
  const std::size_t from = i;
  while (i < n && !is_space(text[i]) && text[i] != '(' && text[i] != ')' && text[i] != ';' &&
         !(text[i] == '?' && i > from))
    ++i;
  return i;
}

// Past the spaces and comments at text[i]; each '\n' passed goes to `newline`.
template <class Newline>
std::size_t skip_blank(const char* text, std::size_t i, std::size_t n, Newline&& newline) {
  while (i < n) {
    if (text[i] == ';') {
      while (i < n && text[i] != '\n') ++i;
    } else if (is_space(text[i])) {
      if (text[i] == '\n') newline(i);
      ++i;
    } else {
      break;
    }
  }
  return i;
}

}  // namespace

// Two passes over the text: the first checks the balance and counts each list's elements, so the
// second can lay every list's elements side by side in one array sized once.
bool parse_sexpr(const std::string& text, const FileName& file, Tree& out, std::vector<Diagnostic>& diags) {
  out.data_.reset();
  auto data = std::make_unique<detail::TreeData>();
  detail::TreeData& t = *data;
  t.file = file;
  const std::size_t n = text.size();
  auto error = [&](SourceLoc loc, std::string msg) {
    diags.push_back(Diagnostic{Severity::Error, std::move(loc), std::move(msg)});
    return false;
  };
  // Offsets are 31 bits (the top bit of a node's position marks a list).
  if (n >= detail::kListBit)
    return error(SourceLoc{file, 0, 0}, "the file is too large for the PDDL reader (at most 2 GiB)");
  // Skips a UTF-8 byte order mark: editors on Windows write one.
  std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  const std::size_t begin = i;
  t.start = static_cast<std::uint32_t>(begin);
  t.text = text.data();
  for (std::size_t k = begin; k < n; ++k)
    if (lower(text[k]) != text[k]) {
      t.lowered = text;
      for (std::size_t j = k; j < n; ++j) t.lowered[j] = lower(t.lowered[j]);
      t.text = t.lowered.data();
      break;
    }
  const char* s = t.text;
  // Upper bounds (a '(' or '\n' in a comment counts too), so neither table grows by doubling.
  t.lists.reserve(static_cast<std::size_t>(std::count(s + begin, s + n, '(')));
  t.newlines.reserve(static_cast<std::size_t>(std::count(s + begin, s + n, '\n')));
  const auto at = [&](std::size_t pos) { return t.loc_at(static_cast<std::uint32_t>(pos)); };
  const auto note_newline = [&](std::size_t k) { t.newlines.push_back(static_cast<std::uint32_t>(k)); };

  // Pass 1: balance, nesting, one definition; each list's element count and ')'.
  // Indices in t.lists of the open lists, innermost last; an open list's `end` holds its '(' until
  // its ')' is met, for the error about a '(' never closed.
  std::vector<std::uint32_t> opened;
  std::size_t node_count = 1;  // the root
  bool have_root = false;
  // Text after the definition's ')': the tree of what came before is still built, so the reader
  // can name a mistake inside it first (btforge/model/pddl_reader/load.cpp).
  std::optional<Diagnostic> trailing;
  std::size_t root_open = 0;
  // Whether each open list (parallel to `opened`) is an action's, whose elements are the
  // :parameters, :precondition and :effect keywords.
  std::vector<bool> action_list;
  // The first place where a token stands in a list that cannot hold it (a section such as
  // (:action or (:objects inside anything but the definition, an action's keyword inside a
  // literal): if the file then ends with lists open, the innermost list open there is the one a
  // ')' is most likely missing from, not the definition that the shifted ')'s leave open.
  struct Misplaced {
    std::uint32_t list;   // the '(' of the innermost list open at the token
    std::uint32_t token;  // where the token starts
  };
  std::optional<Misplaced> misplaced;
  const auto is_keyword = [&](std::size_t from, std::size_t to, const char* word) {
    return to - from == std::strlen(word) && std::memcmp(s + from, word, to - from) == 0;
  };
  while ((i = skip_blank(s, i, n, note_newline)) < n) {
    const char c = s[i];
    if (c == ')' && opened.empty()) return error(at(i), "')' without a matching '('");
    if (have_root && opened.empty()) {
      const SourceLoc open = at(root_open);
      const SourceLoc close = at(t.lists[0].end);
      trailing = Diagnostic{Severity::Error, at(i),
                            "unexpected text after the closing ')' of the definition: the definition opened at " +
                                std::to_string(open.line) + ":" + std::to_string(open.column) +
                                " was closed by the ')' at " + std::to_string(close.line) + ":" +
                                std::to_string(close.column) + " (one ')' too many before it?)"};
      break;
    }
    if (c == '(') {
      if (static_cast<int>(opened.size()) >= kMaxNesting)
        return error(at(i), "parentheses nested deeper than " + std::to_string(kMaxNesting) + " levels");
      if (!opened.empty()) ++t.lists[opened.back()].count;
      if (opened.empty()) root_open = i;
      if (opened.size() >= 2 && !misplaced && i + 1 < n && s[i + 1] == ':')
        misplaced = Misplaced{t.lists[opened.back()].end, static_cast<std::uint32_t>(i)};
      opened.push_back(static_cast<std::uint32_t>(t.lists.size()));
      action_list.push_back(false);
      t.lists.push_back(detail::ListSpan{0, 0, static_cast<std::uint32_t>(i)});
      ++i;
      continue;
    }
    if (c == ')') {
      t.lists[opened.back()].end = static_cast<std::uint32_t>(i);
      opened.pop_back();
      action_list.pop_back();
      have_root = opened.empty();
      ++i;
      continue;
    }
    const std::size_t e = atom_end(s, i, n);
    if (opened.empty())
      return error(at(i), "expected '(' to start the definition, found " + shown(std::string(s + i, e - i)));
    detail::ListSpan& list = t.lists[opened.back()];
    if (s[i] == ':') {
      if (list.count == 0) action_list.back() = is_keyword(i, e, ":action") || is_keyword(i, e, ":durative-action");
      if (!action_list.back() && opened.size() >= 2 && !misplaced &&
          (is_keyword(i, e, ":parameters") || is_keyword(i, e, ":precondition") || is_keyword(i, e, ":effect")))
        misplaced = Misplaced{list.end, static_cast<std::uint32_t>(i)};
    }
    ++list.count;
    i = e;
  }
  if (!opened.empty() && misplaced) {
    const SourceLoc token = at(misplaced->token);
    const std::size_t token_end =
        s[misplaced->token] == '(' ? atom_end(s, misplaced->token + 1, n) : atom_end(s, misplaced->token, n);
    const SourceLoc open = at(t.lists[opened.front()].end);
    return error(at(misplaced->list),
                 "'(' is never closed: " + shown(std::string(s + misplaced->token, token_end - misplaced->token)) +
                     " at " + std::to_string(token.line) + ":" + std::to_string(token.column) +
                     " cannot stand inside the list opened here, so a ')' is missing before it (the file ends "
                     "with the definition opened at " +
                     std::to_string(open.line) + ":" + std::to_string(open.column) + " still open)");
  }
  if (!opened.empty())
    return error(at(t.lists[opened.back()].end), "'(' is never closed: a ')' is missing at the end or inside it");
  if (!have_root) return error(SourceLoc{file, 1, 1}, "empty PDDL file: expected (define ...)");
  for (const detail::ListSpan& l : t.lists) node_count += l.count;
  if (node_count >= detail::kListBit)
    return error(SourceLoc{file, 0, 0}, "the file is too large for the PDDL reader (at most 2 GiB)");

  // Pass 2: the nodes. A list's elements take the next free block when its '(' is met.
  t.slot_count = detail::slot_of(node_count - 1) + 1;
  const std::size_t bytes =
      (t.slot_count * sizeof(SExpr) + detail::kWindowBytes - 1) / detail::kWindowBytes * detail::kWindowBytes;
  t.slots = static_cast<SExpr*>(::operator new (bytes, std::align_val_t{detail::kWindowBytes}));
  const detail::TreeData* address = &t;
  for (std::size_t w = 0; w < t.slot_count; w += detail::kWindow) {
    new (&t.slots[w]) SExpr();
    std::memcpy(static_cast<void*>(&t.slots[w]), &address, sizeof address);
  }
  auto set = [&](std::size_t index, std::uint32_t pos, std::uint32_t arg) {
    SExpr* node = new (&t.slots[detail::slot_of(index)]) SExpr();
    node->node_ = detail::Node{pos, arg};
  };
  struct Open {
    std::uint32_t list;
    std::size_t next;  // the node index of its next element
  };
  std::vector<Open> stack;
  std::size_t free = 1;
  std::uint32_t lists_seen = 0;
  i = begin;
  // Pass 1 found one balanced definition: the loop ends at its ')'.
  for (;;) {
    i = skip_blank(s, i, n, [](std::size_t) {});
    const char c = s[i];
    if (c == ')') {
      stack.pop_back();
      ++i;
      if (stack.empty()) break;
      continue;
    }
    const std::size_t index = stack.empty() ? 0 : stack.back().next++;
    if (c == '(') {
      const std::uint32_t id = lists_seen++;
      t.lists[id].first = static_cast<std::uint32_t>(free);
      set(index, static_cast<std::uint32_t>(i) | detail::kListBit, id);
      stack.push_back(Open{id, free});
      free += t.lists[id].count;
      ++i;
      continue;
    }
    const std::size_t e = atom_end(s, i, n);
    set(index, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(e - i));
    i = e;
  }
  out.data_ = std::move(data);
  if (trailing) {
    diags.push_back(std::move(*trailing));
    return false;
  }
  return true;
}

}  // namespace btforge::model::pddl
