#include "cli/common.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "bt/genome.hpp"

namespace btforge::cli {

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << path << ": error: cannot open file\n";
    return std::nullopt;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      std::cerr << path << ": error: cannot write file\n";
      return false;
    }
    out << content;
    out.flush();
    if (!out) {
      std::cerr << path << ": error: write failed\n";
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::cerr << path << ": error: cannot replace file\n";
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

std::pair<int, int> line_column(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

std::unique_ptr<LoadedDomain> load_domain(const std::string& path, std::size_t max_ground) {
  model::LoadResult loaded = model::load_domain_file(path);
  for (const auto& d : loaded.diagnostics) std::cerr << d.str() << '\n';
  if (!loaded.domain) return nullptr;
  auto out = std::make_unique<LoadedDomain>();
  out->domain = std::move(*loaded.domain);
  for (const auto& d : loaded.diagnostics)
    if (d.severity == model::Severity::Warning) out->warnings.push_back(d);
  model::GroundLimits limits;
  limits.max_ground_actions = max_ground;
  model::GroundResult grounded = model::ground(out->domain, limits);
  for (const auto& d : grounded.diagnostics) std::cerr << d.str() << '\n';
  if (!grounded.grounded) return nullptr;
  for (const auto& d : grounded.diagnostics)
    if (d.severity == model::Severity::Warning) out->warnings.push_back(d);
  out->grounded = std::move(*grounded.grounded);
  out->grounded.domain = &out->domain;
  return out;
}

std::optional<bt::Tree> read_tree(const LoadedDomain& loaded, const std::string& tree_file,
                                  const std::string& genome_text) {
  std::string text = genome_text;
  std::string source = "--genome";
  if (!tree_file.empty()) {
    auto content = read_file(tree_file);
    if (!content) return std::nullopt;
    text = std::move(*content);
    source = tree_file;
  }
  bt::GenomeParse parsed = bt::parse_genome(text, loaded.grounded.vocabulary);
  if (!parsed.ok()) {
    for (const auto& e : parsed.errors) {
      auto [line, column] = line_column(text, e.offset);
      std::cerr << source << ':' << line << ':' << column << ": error: " << e.message << " (token "
                << e.token + 1 << ")\n";
    }
    return std::nullopt;
  }
  return parsed.tree;
}

}  // namespace btforge::cli
