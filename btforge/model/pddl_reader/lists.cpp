// The PDDL reader's (btforge/model/pddl_reader/reader.hpp) diagnostics and the pieces every section is
// made of: a checked name, the (define (KIND NAME) ...) header and a typed list
// "a b - t c - (either u v)" of names or variables.
#include "btforge/model/pddl_reader/reader.hpp"

#include "btforge/model/diagnostic_list.hpp"
#include "btforge/model/names.hpp"

namespace btforge::model::pddl_reader {

void Reader::error(const SourceLoc& loc, std::string msg) { report(Severity::Error, loc, std::move(msg)); }

void Reader::warning(const SourceLoc& loc, std::string msg) { report(Severity::Warning, loc, std::move(msg)); }

void Reader::report(Severity severity, const SourceLoc& loc, std::string msg) {
  const bool is_error = severity == Severity::Error;
  std::size_t& listed = is_error ? errors_listed_ : warnings_listed_;
  if (listed >= kMaxPddlDiagnostics) {
    if (errors_left_out_ + warnings_left_out_ == 0) left_out_at_ = SourceLoc{loc.file, 0, 0};
    ++(is_error ? errors_left_out_ : warnings_left_out_);
    return;
  }
  // One message per place: "p1 p2 - packge" resolves its type once per name, at one token.
  if (loc.line > 0 && !reported_at_
                           .insert(loc.file.str() + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) +
                                   (is_error ? "e" : "w"))
                           .second)
    return;
  ++listed;
  diags_.push_back(Diagnostic{severity, loc, std::move(msg)});
}

void Reader::finish_diagnostics() {
  if (errors_left_out_ > 0) diags_.push_back(left_out_line(errors_left_out_, Severity::Error, left_out_at_));
  if (warnings_left_out_ > 0) diags_.push_back(left_out_line(warnings_left_out_, Severity::Warning, left_out_at_));
}

std::string Reader::shown(const SExpr& e) { return e.is_list ? "a list" : shown_name(e.atom); }

std::string Reader::shown_name(const std::string& name) { return pddl::shown(name); }

bool Reader::check_name(const SExpr& e, const char* what) {
  if (e.is_list) {
    error(e.loc, std::string("expected a ") + what + " name, found a list");
    return false;
  }
  if (!is_identifier(e.atom)) {
    error(e.loc, std::string("invalid ") + what + " name " + shown_name(e.atom) +
                     ": names are letters, digits, '_' and '-', starting with a letter");
    return false;
  }
  if (is_pddl_keyword(e.atom)) {
    error(e.loc,
          shown_name(e.atom) + " is a PDDL keyword and cannot " +
              (what[0] == ':'
                   ? std::string("be a name in the ") + what
                   : std::string(std::string("aeiou").find(what[0]) == std::string::npos ? "name a " : "name an ") +
                         what) +
              ": a condition such as (" + e.atom.str() + " ...) could not be told from it");
    return false;
  }
  return true;
}

// "(define (KIND NAME) ...)": the name, or "" after an error.
std::string Reader::read_header(const SExpr& root, const char* kind) {
  if (!root.has_head("define")) {
    const std::string head = root.head();
    error(root.loc, std::string("expected (define (") + kind + " NAME) ...)" +
                        (head.empty() ? std::string() : ", found (" + pddl::shown(head, false) + " ...)") +
                        (head == "domain" || head == "problem" ? ": the 'define' is missing" : ""));
    return "";
  }
  if (root.items.size() < 2 || !root.items[1].has_head(kind) || root.items[1].items.size() != 2) {
    const SourceLoc& at = root.items.size() < 2 ? root.loc : root.items[1].loc;
    if (root.items.size() >= 2 && root.items[1].has_head(kind == std::string("domain") ? "problem" : "domain"))
      error(at, std::string("expected a ") + kind + " file here, found a " +
                    (kind == std::string("domain") ? "problem" : "domain") +
                    " (btforge takes the domain file first, then the problem file)");
    else
      error(at, std::string("expected (") + kind + " NAME) after define");
    return "";
  }
  const SExpr& name = root.items[1].items[1];
  if (!check_name(name, kind)) return "";
  return name.atom;
}

std::vector<Typed> Reader::typed_list(const SExpr& list, std::size_t from, const char* what, bool variables) {
  std::vector<Typed> out;
  std::size_t pending = 0;  // entries of `out` still waiting for a type
  // The entry before was a refused name: a '-' after it has its name, only a bad one (one error
  // for one bad token).
  bool refused = false;
  for (std::size_t i = from; i < list.items.size(); ++i) {
    const SExpr& e = list.items[i];
    if (e.is_atom("-")) {
      if (i + 1 >= list.items.size()) {
        error(e.loc, std::string("'-' without a type after it in the ") + what);
        // The variables before it take the unknown type, as after an unknown type's error, so
        // that their uses add no type mismatch against 'object' to this one error.
        if (variables)
          for (std::size_t k = out.size() - pending; k < out.size(); ++k) out[k].type = {kTypeLeftOut};
        return out;
      }
      const SExpr& t = list.items[++i];
      std::vector<std::string> type;
      if (t.has_head("either")) {
        for (std::size_t k = 1; k < t.items.size(); ++k)
          if (check_name(t.items[k], "type")) type.push_back(t.items[k].atom);
        if (type.empty()) error(t.loc, "(either) names no type");
      } else if (check_name(t, "type")) {
        type.push_back(t.atom);
      }
      if (pending == 0 && !refused) error(e.loc, std::string("'-' with no name before it in the ") + what);
      refused = false;
      for (std::size_t k = out.size() - pending; k < out.size(); ++k) {
        out[k].type = type;
        out[k].type_loc = t.loc;
      }
      pending = 0;
      continue;
    }
    refused = true;
    if (e.is_list) {
      error(e.loc, std::string("expected a name in the ") + what + ", found a list");
      continue;
    }
    std::string name = e.atom;
    if (variables) {
      if (name.size() < 2 || name[0] != '?') {
        error(e.loc, "expected a variable (?name) in the " + std::string(what) + ", found " + shown_name(name));
        continue;
      }
      name = name.substr(1);
      if (!is_identifier(name)) {
        error(e.loc, "invalid variable name " + shown_name(e.atom));
        continue;
      }
    } else if (!check_name(e, what)) {
      continue;
    }
    refused = false;
    out.push_back(Typed{name, e.loc, {}, e.loc});
    ++pending;
  }
  return out;
}

}  // namespace btforge::model::pddl_reader
