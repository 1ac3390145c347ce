#pragma once
// PDDL's surface syntax: s-expressions with the position of every token. Names are lowercased
// (PDDL is case-insensitive); ';' starts a comment that runs to the end of the line.
//
// A parsed file is a pddl::Tree: one array of 8-byte nodes (SExpr), a list's elements side by
// side in it, atoms as offsets into the (lowercased) text and positions as byte offsets, turned
// into line and column only when a location is asked for. A file of 7 M one-letter atoms so
// costs about 5 times its size, not 57 (bench/planner/pddl_reader_scale.sh).
#include <cstdint>
#include <cstring>
#include <iterator>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "btforge/model/diagnostic.hpp"

namespace btforge::model::pddl {

class SExpr;
class Tree;

namespace detail {

// What every node stores; the fields of SExpr below are views of it.
struct Node {
  std::uint32_t pos;  // byte offset of the atom or the '(' in the text; top bit: a list
  std::uint32_t arg;  // an atom's length, a list's index in TreeData::lists
};
constexpr std::uint32_t kListBit = 0x80000000u;

// The node array is aligned to windows of kWindow slots, and the first slot of each holds the
// tree's address: a node finds its tree by rounding its own address down, so it stores no index
// or pointer. Node i (0: the root) sits in slot i + i / (kWindow - 1) + 1.
constexpr std::size_t kWindow = std::size_t{1} << 16;
constexpr std::size_t kWindowBytes = kWindow * sizeof(Node);
inline std::size_t slot_of(std::size_t i) { return i + i / (kWindow - 1) + 1; }

struct TreeData;
const TreeData& tree_of(const Node& n);
std::string_view atom_text(const Node& n);
std::size_t list_size(const Node& n);
const SExpr& list_item(const Node& n, std::size_t i);
SourceLoc node_loc(const Node& n);
SourceLoc node_end(const Node& n);

// An atom's text: reads as a std::string does (compare, concatenate, convert), so the readers
// need not know it is an offset into the file's text.
struct AtomField {
  Node node;
  std::string_view view() const { return atom_text(node); }
  operator std::string_view() const { return view(); }          // NOLINT(google-explicit-constructor)
  operator std::string() const { return std::string(view()); }  // NOLINT(google-explicit-constructor)
  std::string str() const { return std::string(view()); }
  bool empty() const { return view().empty(); }
  std::size_t size() const { return view().size(); }
  std::size_t length() const { return view().size(); }
  const char* data() const { return view().data(); }
  // As std::string's: [size()] reads '\0'.
  char operator[](std::size_t i) const { return i < size() ? view()[i] : '\0'; }
  char front() const { return (*this)[0]; }
  char back() const { return empty() ? '\0' : view().back(); }
  std::string substr(std::size_t from, std::size_t n = std::string::npos) const {
    return std::string(view().substr(from, n));
  }
  std::size_t find(char c, std::size_t from = 0) const { return view().find(c, from); }
  std::size_t find(std::string_view s, std::size_t from = 0) const { return view().find(s, from); }
  int compare(std::string_view s) const { return view().compare(s); }
};

inline bool operator==(const AtomField& a, std::string_view b) { return a.view() == b; }
inline bool operator==(const AtomField& a, const std::string& b) { return a.view() == b; }
inline bool operator==(const AtomField& a, const char* b) { return a.view() == b; }
inline bool operator==(std::string_view a, const AtomField& b) { return b == a; }
inline bool operator==(const std::string& a, const AtomField& b) { return b == a; }
inline bool operator==(const char* a, const AtomField& b) { return b == a; }
inline bool operator==(const AtomField& a, const AtomField& b) { return a.view() == b.view(); }
template <class T>
bool operator!=(const AtomField& a, const T& b) {
  return !(a == b);
}
inline bool operator!=(const std::string& a, const AtomField& b) { return !(b == a); }
inline bool operator!=(const char* a, const AtomField& b) { return !(b == a); }
inline bool operator!=(std::string_view a, const AtomField& b) { return !(b == a); }
inline bool operator<(const AtomField& a, const AtomField& b) { return a.view() < b.view(); }
inline std::string operator+(const AtomField& a, const std::string& b) { return a.str() + b; }
inline std::string operator+(const AtomField& a, const char* b) { return a.str() + b; }
inline std::string operator+(const AtomField& a, char b) { return a.str() + b; }
inline std::string operator+(const std::string& a, const AtomField& b) { return a + b.str(); }
inline std::string operator+(std::string&& a, const AtomField& b) { return std::move(a.append(b.view())); }
inline std::string operator+(const char* a, const AtomField& b) { return a + b.str(); }
inline std::string operator+(char a, const AtomField& b) { return a + b.str(); }
inline std::ostream& operator<<(std::ostream& os, const AtomField& a) { return os << a.view(); }

// A list's elements: indexable, sized and iterable as a std::vector<SExpr> is, though they lie
// side by side in the tree's one node array.
struct ItemsField {
  class Iterator {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = SExpr;
    using difference_type = std::ptrdiff_t;
    using pointer = const SExpr*;
    using reference = const SExpr&;
    Iterator(const Node* list, std::size_t i) : list_(list), i_(i) {}
    const SExpr& operator*() const { return list_item(*list_, i_); }
    const SExpr* operator->() const { return &**this; }
    const SExpr& operator[](difference_type k) const { return list_item(*list_, i_ + static_cast<std::size_t>(k)); }
    Iterator& operator++() { return ++i_, *this; }
    Iterator operator++(int) { return Iterator(list_, i_++); }
    Iterator& operator--() { return --i_, *this; }
    Iterator& operator+=(difference_type k) { return i_ += static_cast<std::size_t>(k), *this; }
    Iterator operator+(difference_type k) const { return Iterator(list_, i_ + static_cast<std::size_t>(k)); }
    Iterator operator-(difference_type k) const { return Iterator(list_, i_ - static_cast<std::size_t>(k)); }
    difference_type operator-(const Iterator& o) const {
      return static_cast<difference_type>(i_) - static_cast<difference_type>(o.i_);
    }
    bool operator==(const Iterator& o) const { return i_ == o.i_; }
    bool operator!=(const Iterator& o) const { return i_ != o.i_; }
    bool operator<(const Iterator& o) const { return i_ < o.i_; }

   private:
    const Node* list_;
    std::size_t i_;
  };

  Node node;
  std::size_t size() const { return list_size(node); }
  bool empty() const { return size() == 0; }
  Iterator begin() const { return Iterator(&node, 0); }
  Iterator end() const { return Iterator(&node, size()); }
  const SExpr& operator[](std::size_t i) const { return list_item(node, i); }
  const SExpr& front() const { return (*this)[0]; }
  const SExpr& back() const { return (*this)[size() - 1]; }
};

// A location, computed when read (a line table search): converts to SourceLoc.
struct LocField {
  Node node;
  SourceLoc get() const { return node_loc(node); }
  operator SourceLoc() const { return get(); }  // NOLINT(google-explicit-constructor)
};
struct EndField {
  Node node;
  SourceLoc get() const { return node_end(node); }
  operator SourceLoc() const { return get(); }  // NOLINT(google-explicit-constructor)
};

struct IsListField {
  Node node;
  operator bool() const { return (node.pos & kListBit) != 0; }  // NOLINT(google-explicit-constructor)
};

}  // namespace detail

// One node of a Tree; lives only in its tree's array (not copyable: a copy would lose its tree).
// Its fields read as the members of the old value type: `e.is_list`, `e.atom == "x"`,
// `e.items[i]`, `e.items.size()`, `for (const SExpr& x : e.items)`, `error(e.loc, ...)`.
class SExpr {
 public:
  union {
    detail::Node node_;
    detail::IsListField is_list;
    detail::AtomField atom;    // a name, "?var", ":keyword" or "-" (lists: empty)
    detail::LocField loc;      // of the atom, or of a list's '('
    detail::ItemsField items;  // a list's elements (atoms: none)
    detail::EndField end;      // a list's ')' (atoms: the atom's position)
  };

  SExpr(const SExpr&) = delete;
  SExpr& operator=(const SExpr&) = delete;

  bool is_atom(std::string_view text) const { return !is_list && atom.view() == text; }
  // A list whose first element is the atom `head`.
  bool has_head(std::string_view head) const { return is_list && !items.empty() && items[0].is_atom(head); }
  std::string head() const { return is_list && !items.empty() && !items[0].is_list ? items[0].atom.str() : ""; }

 private:
  friend bool parse_sexpr(const std::string& text, const FileName& file, Tree& out, std::vector<Diagnostic>& diags);
  SExpr() : node_{0, 0} {}
};
static_assert(sizeof(SExpr) == 8, "a node is two 32-bit words");

namespace detail {

struct ListSpan {
  std::uint32_t first;  // node index of the first element
  std::uint32_t count;
  std::uint32_t end;  // byte offset of the ')'
};

struct TreeData {
  const char* text = nullptr;  // the lowercased text: the caller's when it had no capital
  std::string lowered;         // else this copy
  FileName file;
  std::uint32_t start = 0;              // where line 1 starts (after a byte order mark)
  std::vector<std::uint32_t> newlines;  // offsets of every '\n' before the end of the definition
  std::vector<ListSpan> lists;          // [list index], in the order their '(' appear
  SExpr* slots = nullptr;               // kWindowBytes-aligned; see kWindow
  std::size_t slot_count = 0;
  SourceLoc loc_at(std::uint32_t pos) const;
  const SExpr& node(std::size_t i) const { return slots[slot_of(i)]; }
  TreeData() = default;
  TreeData(const TreeData&) = delete;
  TreeData& operator=(const TreeData&) = delete;
  ~TreeData();
};

inline const TreeData& tree_of(const Node& n) {
  const auto window = reinterpret_cast<std::uintptr_t>(&n) & ~(std::uintptr_t{kWindowBytes} - 1);
  const TreeData* data = nullptr;
  std::memcpy(&data, reinterpret_cast<const void*>(window), sizeof data);
  return *data;
}
inline std::string_view atom_text(const Node& n) {
  if (n.pos & kListBit) return {};
  return {tree_of(n).text + n.pos, n.arg};
}
inline std::size_t list_size(const Node& n) { return n.pos & kListBit ? tree_of(n).lists[n.arg].count : 0; }
inline const SExpr& list_item(const Node& n, std::size_t i) {
  const TreeData& t = tree_of(n);
  return t.node(t.lists[n.arg].first + i);
}
inline SourceLoc node_loc(const Node& n) { return tree_of(n).loc_at(n.pos & ~kListBit); }
inline SourceLoc node_end(const Node& n) {
  const TreeData& t = tree_of(n);
  return t.loc_at(n.pos & kListBit ? t.lists[n.arg].end : n.pos);
}

}  // namespace detail

// A parsed file: owns its nodes (and the lowercased copy of a text with capitals). It reads the
// caller's text in place otherwise, so that text must outlive the tree.
class Tree {
 public:
  bool empty() const { return !data_; }
  const SExpr& root() const { return data_->node(0); }
  // The root wherever an SExpr is expected: read_domain(tree) reads it.
  operator const SExpr&() const { return root(); }  // NOLINT(google-explicit-constructor)

 private:
  friend bool parse_sexpr(const std::string& text, const FileName& file, Tree& out, std::vector<Diagnostic>& diags);
  std::unique_ptr<detail::TreeData> data_;
};

// A token as a PDDL message quotes it: bt::shown_token's form (btforge/bt/tree_parse.hpp: quoted, cut,
// control bytes as \xNN), with bytes that are not UTF-8 written as \xNN too, so a hostile file
// cannot move the terminal's cursor, flood it or print raw binary.
std::string shown(const std::string& token, bool quoted = true);

// Lists nest at most this deep: deeper input is refused, so no reader recursion overflows.
constexpr int kMaxNesting = 200;

// The single top-level list of `text`; false (with an error in `diags`) when the text is not
// exactly one balanced list. Every location shares `file` (btforge/model/diagnostic.hpp, FileName).
// When the only fault is text after the definition's ')', `out` still holds the definition (and
// the error says where it opened and which ')' closed it), so a reader can look inside for the
// mistake that closed it early.
// `out` may point into `text` (see Tree).
bool parse_sexpr(const std::string& text, const FileName& file, Tree& out, std::vector<Diagnostic>& diags);

}  // namespace btforge::model::pddl
