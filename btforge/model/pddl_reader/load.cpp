// The PDDL entry points declared in btforge/model/pddl_reader.hpp (load_pddl_files, load_pddl_text,
// is_pddl_file), and the order one pddl_reader::Reader (btforge/model/pddl_reader/reader.hpp) reads a
// domain and a problem in. Anyone may call the entry points.
#include "btforge/model/pddl_reader.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "btforge/model/diagnostic_list.hpp"
#include "btforge/model/names.hpp"
#include "btforge/model/pddl_reader/reader.hpp"

namespace btforge::model::pddl_reader {

LoadResult Reader::run(const std::string& domain_text, const std::string& domain_file, const std::string& problem_text,
                       const std::string& problem_file) {
  domain_.file = domain_file;
  domain_.problem_file = problem_file;
  pddl::Tree d, p;
  // One shared name per file: every location of its tokens and atoms points at it.
  if (parse(domain_text, domain_file, d, &Reader::read_domain)) check_derived_uses();
  if (!has_errors(diags_) && parse(problem_text, problem_file, p, &Reader::read_problem) && !has_errors(diags_))
    mark_used_predicates(d, p);
  p = pddl::Tree();  // :init's atoms are built once its s-expressions are freed
  build_init();
  check_derived_init();
  if (!has_errors(diags_)) finish_types();
  if (!has_errors(diags_)) compile_adl();
  if (!has_errors(diags_)) stratify();
  // Last: a load that failed says what failed, not what else it would have warned about.
  if (!has_errors(diags_))
    for (Diagnostic& w : unused_predicate_warnings(domain_.predicates, predicate_used_))
      warning(w.loc, std::move(w.message));
  finish_diagnostics();
  LoadResult result;
  if (!has_errors(diags_)) result.domain = std::move(domain_);
  result.diagnostics = std::move(diags_);
  return result;
}

// A predicate is used where a list in an action, a :derived body, :init or the goal has it as
// its head: what the text names, as the YAML reader counts it, whatever the compilation keeps.
void Reader::mark_used_predicates(const SExpr& domain, const SExpr& problem) {
  std::vector<char>& used = predicate_used_;
  // The goal's own atom (formulas.cpp, compile_goal) is declared later: used, never warned about.
  used.assign(domain_.predicates.size(), 0);
  std::vector<const SExpr*> todo;
  for (std::size_t i = 2; i < domain.items.size(); ++i) {
    const SExpr& s = domain.items[i];
    if (s.has_head(":action"))
      todo.push_back(&s);
    else if (s.has_head(":derived") && s.items.size() >= 3)
      todo.push_back(&s.items[2]);  // the head (items[1]) defines the predicate
  }
  for (std::size_t i = 2; i < problem.items.size(); ++i)
    if (problem.items[i].has_head(":init") || problem.items[i].has_head(":goal")) todo.push_back(&problem.items[i]);
  while (!todo.empty()) {
    const SExpr& e = *todo.back();
    todo.pop_back();
    if (!e.is_list) continue;
    if (!e.items.empty() && !e.items[0].is_list) {
      const auto it = predicate_ids_.find(e.items[0].atom);
      if (it != predicate_ids_.end()) used[bt::to_index(it->second)] = 1;
    }
    for (const SExpr& x : e.items) todo.push_back(&x);
  }
}

// A definition closed early by a stray ')' leaves text after it; the mistake is often inside
// (a dangling '-', a list closed too soon): the first error read there, before the ')' that
// closed the definition, comes first, then where the definition opened and closed. Without
// `define` the header's error says it all.
bool Reader::parse(const std::string& text, const std::string& file, pddl::Tree& tree,
                   void (Reader::*read)(const SExpr&)) {
  if (std::optional<Diagnostic> binary = binary_content(text, file, "a PDDL domain or problem is a text file")) {
    diags_.push_back(std::move(*binary));
    return false;
  }
  std::vector<Diagnostic> lexed;
  const bool ok = pddl::parse_sexpr(text, FileName(file), tree, lexed);
  if (ok) {
    (this->*read)(tree);
    return true;
  }
  if (!tree.empty()) {
    const SExpr& root = tree.root();
    const SourceLoc close = root.end;
    const std::size_t before = diags_.size();
    (this->*read)(root);
    auto inside =
        std::find_if(diags_.begin() + static_cast<std::ptrdiff_t>(before), diags_.end(), [&](const Diagnostic& x) {
          return x.severity == Severity::Error &&
                 (x.loc.line < close.line || (x.loc.line == close.line && x.loc.column < close.column));
        });
    std::optional<Diagnostic> first;
    if (inside != diags_.end()) first = *inside;
    diags_.resize(before);
    if (first) diags_.push_back(std::move(*first));
    if (!root.has_head("define") && first) return false;
  }
  diags_.insert(diags_.end(), lexed.begin(), lexed.end());
  return false;
}

}  // namespace btforge::model::pddl_reader

namespace btforge::model {

LoadResult load_pddl_text(const std::string& domain_text, const std::string& domain_file,
                          const std::string& problem_text, const std::string& problem_file) {
  return pddl_reader::Reader().run(domain_text, domain_file, problem_text, problem_file);
}

LoadResult load_pddl_files(const std::string& domain_path, const std::string& problem_path) {
  LoadResult r;
  const auto domain_text = read_source_file(domain_path, "domain", r.diagnostics);
  const auto problem_text = read_source_file(problem_path, "problem", r.diagnostics);
  if (!domain_text || !problem_text) return r;
  return load_pddl_text(*domain_text, domain_path, *problem_text, problem_path);
}

namespace {

bool has_pddl_extension(const std::string& path) {
  const std::string ext = ".pddl";
  if (path.size() < ext.size()) return false;
  std::string tail = path.substr(path.size() - ext.size());
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == ext;
}

// The first token of the text's first 64 KiB, comments skipped, is '('. Fed character by
// character, so a file is read only as far as needed: a getline on /dev/zero or a huge one-line
// file would read for ever before the capped reader could refuse it.
class FirstTokenIsParen {
 public:
  // False once the answer is known (answer()).
  bool feed(char c) {
    if (++seen_ > 65536) return false;
    if (in_comment_) {
      in_comment_ = c != '\n';
      return true;
    }
    if (c == ';') {
      in_comment_ = true;
      return true;
    }
    if (std::isspace(static_cast<unsigned char>(c))) return true;
    paren_ = c == '(';
    return false;
  }
  bool answer() const { return paren_; }

 private:
  int seen_ = 0;
  bool in_comment_ = false;
  bool paren_ = false;
};

}  // namespace

bool is_pddl_file(const std::string& path) {
  if (has_pddl_extension(path)) return true;
  std::ifstream in(path, std::ios::binary);
  FirstTokenIsParen first;
  char c = 0;
  while (in.get(c) && first.feed(c)) {}
  return first.answer();
}

std::string pddl_file_alone_message(const std::string& text) {
  pddl::Tree tree;
  std::vector<Diagnostic> ignored;
  pddl::parse_sexpr(text, FileName(""), tree, ignored);
  const bool problem = !tree.empty() && tree.root().has_head("define") && tree.root().items.size() >= 2 &&
                       tree.root().items[1].has_head("problem");
  return problem ? "this is a PDDL problem; give its domain file first: DOMAIN.pddl PROBLEM.pddl"
                 : "a PDDL domain needs its problem file after it: DOMAIN.pddl PROBLEM.pddl";
}

bool is_pddl_text(const std::string& path, const std::string& text) {
  if (has_pddl_extension(path)) return true;
  FirstTokenIsParen first;
  for (const char c : text)
    if (!first.feed(c)) break;
  return first.answer();
}

}  // namespace btforge::model
