#include "btforge/planner/analysis/cycles.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

namespace btforge::planner {

Cycles::Cycles(const model::Grounded& g, const std::vector<char>& usable) {
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  const std::size_t n = g.literal_count();
  Graph graph(n);
  bt::IdVector<char, model::LiteralId> self(n, 0);
  for (std::size_t a = 0; a < g.action_count(); ++a) {
    if (!usable[a]) continue;
    const auto& act = g.actions[a];
    for (model::LiteralId c : act.add)
      for (model::LiteralId p : act.pre) {
        if (p == c)
          self[c] = 1;
        else
          boost::add_edge(bt::to_index(c), bt::to_index(p), graph);
      }
  }
  std::vector<int> comp(n, 0);
  const int count = n == 0 ? 0
                           : boost::strong_components(graph, boost::make_iterator_property_map(
                                                                 comp.begin(), boost::get(boost::vertex_index, graph)));
  component_.vector().assign(comp.begin(), comp.end());
  bt::IdVector<int, std::int32_t> size(bt::to_index(count), 0);  // by component
  for (int c : comp) ++size[c];
  cyclic_.assign(bt::to_index(count), 0);
  for (std::size_t l = 0; l < n; ++l)
    if (size[comp[l]] > 1 || self[l]) cyclic_[comp[l]] = 1;
}

}  // namespace btforge::planner
