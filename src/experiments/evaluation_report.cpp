#include "experiments/evaluation_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "experiments/plot.h"
#include "tasks/tasks.h"

namespace di::experiments {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Tally {
  int tried = 0;
  int solved = 0;
  double time_s = 0;
  std::int64_t queries = 0;
  std::int64_t posed = 0;
  double rate() const { return tried ? 100.0 * solved / tried : kNaN; }
};

// (experiment, task, method, validation, objects) -> tally, over solve rows.
using Key = std::tuple<std::string, std::string, std::string, int, int>;

std::map<Key, Tally> tally_solves(const std::vector<Json>& rows) {
  std::map<Key, Tally> out;
  for (const Json& r : rows) {
    if (r["kind"] != "solve")
      continue;
    const std::string experiment = r["experiment"];
    const int validation = experiment == "fig6" ? r["validation"].get<int>() : 0;
    Tally& t = out[{experiment, r["task"], r["method"], validation, r["objects"].get<int>()}];
    ++t.tried;
    t.solved += r["success"].get<bool>();
    t.time_s += r["time_s"].get<double>();
    t.queries += r["motion_queries"].get<std::int64_t>();
  }
  return out;
}

// The tallies whose key `match` accepts, summed.
template <class Match>
Tally sum_matching(const std::map<Key, Tally>& tallies, Match match) {
  Tally total;
  for (const auto& [k, t] : tallies)
    if (match(k)) {
      total.tried += t.tried;
      total.solved += t.solved;
      total.time_s += t.time_s;
      total.queries += t.queries;
    }
  return total;
}

// Task names of the rows of `experiment`, in the paper's order, then the others (task files) by
// name.
std::vector<std::string> tasks_in(const std::vector<Json>& rows, const std::string& experiment) {
  std::set<std::string> present;
  for (const Json& r : rows)
    if (r["experiment"] == experiment)
      present.insert(r["task"].get<std::string>());
  std::vector<std::string> out;
  for (const tasks::TaskInfo& t : tasks::task_list())
    if (present.erase(t.name))
      out.push_back(t.name);
  out.insert(out.end(), present.begin(), present.end());
  return out;
}

std::set<int> values_of(const std::map<Key, Tally>& tallies, const std::string& experiment,
                        bool validation) {
  std::set<int> out;
  for (const auto& [k, t] : tallies)
    if (std::get<0>(k) == experiment)
      out.insert(validation ? std::get<3>(k) : std::get<4>(k));
  return out;
}

PlotSeries rate_series(const std::map<Key, Tally>& tallies, const Key& base,
                       const std::set<int>& xs, bool over_validation, std::string label,
                       int color) {
  PlotSeries s;
  s.label = std::move(label);
  s.color = color;
  for (const int x : xs) {
    const Tally total = sum_matching(tallies, [&](const Key& k) {
      return std::get<0>(k) == std::get<0>(base) && std::get<1>(k) == std::get<1>(base) &&
             std::get<2>(k) == std::get<2>(base) &&
             (over_validation ? std::get<3>(k) : std::get<4>(k)) == x;
    });
    if (total.tried == 0)
      continue;
    const auto [lo, hi] = wilson_interval(total.solved, total.tried);
    s.x.push_back(x);
    s.y.push_back(total.rate());
    s.lo.push_back(100 * lo);
    s.hi.push_back(100 * hi);
  }
  return s;
}

PlotPanel rate_panel(const std::string& title, const std::set<int>& xs,
                     const std::string& x_label) {
  PlotPanel p;
  p.title = title;
  p.x_label = x_label;
  p.y_label = "success (%)";
  p.x_min = *xs.begin() - 0.5;
  p.x_max = *xs.rbegin() + 0.5;
  p.y_min = 0;
  p.y_max = 100;
  p.x_ticks.assign(xs.begin(), xs.end());
  return p;
}

// ours-physics: ours' domain and problems solved in the physical world (evaluate --physics).
const std::vector<std::string> kFig4Methods = {"ours", "bc-logical", "bc-continuous", "bc-hybrid",
                                               "ours-physics"};
const std::vector<std::string> kFig5Methods = {"ours", "contraction", "hill-climbing", "rib"};

int method_color(const std::string& m) {
  const auto& all = method_names();
  return static_cast<int>(std::find(all.begin(), all.end(), m) - all.begin());
}

std::string first_bc(const std::map<Key, Tally>& tallies, const std::string& experiment) {
  for (const auto& [k, t] : tallies)
    if (std::get<0>(k) == experiment && std::get<2>(k) != "ours")
      return std::get<2>(k);
  return "";
}

// Search rows: (task, method) -> rows over the methods' seeds.
// fig5's searches are those of its |Q_v| and number of demonstrations, which a baseline's search
// row tells (fig4's and the others' searches of Algorithm 1 are from one demonstration).
struct Fig5Setting {
  int validation = -1;
  int demonstrations = -1;
};

Fig5Setting fig5_setting(const std::vector<Json>& rows) {
  for (const Json& r : rows)
    if (r["kind"] == "search" && r["method"] != "ours")
      return {r["validation"].get<int>(), r["demonstrations"].get<int>()};
  return {};
}

std::map<std::pair<std::string, std::string>, std::vector<const Json*>> searches(
    const std::vector<Json>& rows, const Fig5Setting& setting) {
  std::map<std::pair<std::string, std::string>, std::vector<const Json*>> out;
  for (const Json& r : rows)
    if (r["kind"] == "search" && r["validation"].get<int>() == setting.validation &&
        r["demonstrations"].get<int>() == setting.demonstrations)
      out[{r["task"], r["method"]}].push_back(&r);
  return out;
}

struct QueryStats {
  double mean = kNaN, lo = kNaN, hi = kNaN, sd = 0, posed = kNaN;
  int runs = 0, solved = 0;
};

QueryStats query_stats(const std::vector<const Json*>& rows) {
  QueryStats s;
  if (rows.empty())
    return s;
  double sum = 0, posed = 0;
  s.lo = std::numeric_limits<double>::infinity();
  s.hi = 0;
  for (const Json* r : rows) {
    const double q = (*r)["motion_queries"].get<double>();
    sum += q;
    posed += (*r)["posed_motion_queries"].get<double>();
    s.lo = std::min(s.lo, q);
    s.hi = std::max(s.hi, q);
    s.solved += (*r)["success"].get<bool>();
  }
  s.runs = static_cast<int>(rows.size());
  s.mean = sum / s.runs;
  s.posed = posed / s.runs;
  double var = 0;
  for (const Json* r : rows)
    var += std::pow((*r)["motion_queries"].get<double>() - s.mean, 2);
  s.sd = s.runs > 1 ? std::sqrt(var / (s.runs - 1)) : 0;
  return s;
}

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string base64(const std::string& in) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    out += {table[v >> 18], table[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v =
        (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
  }
  return out;
}

std::string percent(double v) {
  return std::isnan(v) ? "–" : fmt::format("{:.0f}", v);
}

}  // namespace

const std::vector<PaperTable1Row>& paper_table1() {
  static const std::vector<PaperTable1Row> rows = {
      {"cook-and-plate", {100, 100, 100, 100, 100, 40, 50}},
      {"unpack-and-cook", {100, 100, 100, 100, 100, 80, 50}},
      {"labeling", {100, 100, 100, 100, 100, 100, 100}},
  };
  return rows;
}

std::vector<EvaluationFigure> evaluation_figures(const std::vector<Json>& rows) {
  const std::map<Key, Tally> tallies = tally_solves(rows);
  std::vector<EvaluationFigure> out;

  if (const auto names = tasks_in(rows, "fig4"); !names.empty()) {
    std::vector<PlotPanel> panels;
    for (const std::string& task : names) {
      PlotPanel p = rate_panel(task, values_of(tallies, "fig4", false), "objects");
      p.reference = kPaperFig4Claim;
      for (const std::string& m : kFig4Methods) {
        PlotSeries s = rate_series(tallies, {"fig4", task, m, 0, 0},
                                   values_of(tallies, "fig4", false), false, m, method_color(m));
        if (!s.x.empty())
          p.series.push_back(std::move(s));
      }
      panels.push_back(std::move(p));
    }
    out.push_back({"fig4", "fig4.svg",
                   "Fig. 4: planning success per basic task (dashed: the paper's 90 %)",
                   draw_svg_figure("Fig. 4 — planning success on test problems (95 % Wilson "
                                   "intervals; dashed: the paper's 90 %)",
                                   panels, 3, 230, 150)});
  }

  if (const Fig5Setting setting = fig5_setting(rows); setting.validation > 0) {
    const auto by = searches(rows, setting);
    std::vector<std::string> names;
    for (const tasks::TaskInfo& t : tasks::task_list())
      for (const std::string& m : kFig5Methods)
        if (by.count({t.name, m}) && std::find(names.begin(), names.end(), t.name) == names.end())
          names.push_back(t.name);
    PlotPanel p;
    p.title = fmt::format("|Q_v| = {}, {} demonstrations per task", setting.validation,
                          setting.demonstrations);
    p.y_label = "queries (log)";
    p.categories = names;
    p.log_y = true;
    p.y_min = 1;
    double top = 10;
    for (const std::string& m : kFig5Methods) {
      PlotSeries s;
      s.label = m == "rib" ? "rib (mean, min–max)" : m;
      s.color = method_color(m);
      for (const std::string& task : names) {
        const auto it = by.find({task, m});
        const QueryStats st = it == by.end() ? QueryStats{} : query_stats(it->second);
        s.y.push_back(st.mean);
        s.lo.push_back(st.runs > 1 ? std::max(1.0, st.lo) : kNaN);
        s.hi.push_back(st.runs > 1 ? st.hi : kNaN);
        s.marker.push_back(st.posed);
        s.flagged.push_back(st.runs > 0 && st.solved < st.runs);
        if (!std::isnan(st.hi))
          top = std::max(top, st.hi);
      }
      p.series.push_back(std::move(s));
    }
    p.y_max = std::pow(10, std::ceil(std::log10(top * 1.05)));
    out.push_back({"fig5", "fig5.svg", "Fig. 5: motion-planner queries of the domain search",
                   draw_svg_figure("Fig. 5 — motion-planner queries spent by the domain search "
                                   "(bars: posed + memoized, the paper's count)",
                                   {p}, 1, 900, 300,
                                   {{"posed only", false}, {"a run found no domain", true}})});
  }

  if (const auto names = tasks_in(rows, "fig6"); !names.empty()) {
    std::vector<PlotPanel> panels;
    const std::set<int> qs = values_of(tallies, "fig6", true);
    for (const std::string& task : names) {
      PlotPanel p = rate_panel(task, qs, "|Q_v|");
      p.series.push_back(rate_series(tallies, {"fig6", task, "ours", 0, 0}, qs, true, "ours",
                                     method_color("ours")));
      panels.push_back(std::move(p));
    }
    out.push_back({"fig6", "fig6.svg", "Fig. 6: success against the number of validation problems",
                   draw_svg_figure("Fig. 6 — success on fresh problems of the domain Algorithm 1 "
                                   "finds with |Q_v| validation problems",
                                   panels, 3, 230, 150)});
  }

  if (const auto names = tasks_in(rows, "table1"); !names.empty()) {
    std::vector<PlotPanel> panels;
    const std::set<int> ns = values_of(tallies, "table1", false);
    for (const std::string& task : names) {
      PlotPanel p = rate_panel(task, ns, "objects");
      for (const char* m : {"ours", "ours-physics"}) {
        PlotSeries s =
            rate_series(tallies, {"table1", task, m, 0, 0}, ns, false, m, method_color(m));
        if (!s.x.empty())
          p.series.push_back(std::move(s));
      }
      for (const PaperTable1Row& paper : paper_table1()) {
        if (paper.task != task)
          continue;
        PlotSeries s;
        s.label = "paper (Table I)";
        s.color = 8;
        s.dashed = true;
        for (std::size_t i = 0; i < paper.success.size(); ++i) {
          s.x.push_back(3 + static_cast<double>(i));
          s.y.push_back(paper.success[i]);
        }
        p.series.push_back(std::move(s));
      }
      panels.push_back(std::move(p));
    }
    out.push_back({"table1", "table1.svg", "Table I: success on the composed tasks",
                   draw_svg_figure("Table I — success on the composed tasks, one demonstration "
                                   "each (dashed: the paper's)",
                                   panels, 3, 230, 150)});
  }

  if (const auto names = tasks_in(rows, "scale"); !names.empty()) {
    std::vector<PlotPanel> panels;
    const std::set<int> ns = values_of(tallies, "scale", false);
    const std::string bc = first_bc(tallies, "scale");
    for (const std::string& task : names) {
      PlotPanel p = rate_panel(task, ns, "objects");
      p.x_min = *ns.begin() - 1;
      p.x_max = *ns.rbegin() + 1;
      for (const std::string& m : {std::string("ours"), bc}) {
        PlotSeries s =
            rate_series(tallies, {"scale", task, m, 0, 0}, ns, false, m, method_color(m));
        if (!s.x.empty())
          p.series.push_back(std::move(s));
      }
      panels.push_back(std::move(p));
    }
    out.push_back({"scale", "scale.svg", "Scale: success beyond nine objects",
                   draw_svg_figure("Scale (beyond the paper) — success with more objects than "
                                   "the paper's nine",
                                   panels, 3, 230, 150)});
  }
  return out;
}

std::string evaluation_report_html(const ResultsFile& results,
                                   const std::vector<EvaluationFigure>& figures,
                                   const ReportContext& context) {
  const std::vector<Json>& rows = results.rows;
  const std::map<Key, Tally> tallies = tally_solves(rows);
  std::vector<std::string> differences;
  std::string body;
  const auto table = [](const std::vector<std::string>& head,
                        const std::vector<std::vector<std::string>>& cells) {
    std::string t = "<table><tr>";
    for (const std::string& h : head)
      t += "<th>" + escape(h) + "</th>";
    t += "</tr>";
    for (const auto& row : cells) {
      t += "<tr>";
      for (const std::string& c : row)
        t += "<td>" + escape(c) + "</td>";
      t += "</tr>";
    }
    return t + "</table>";
  };
  const auto figure = [&](const std::string& experiment) {
    for (const EvaluationFigure& f : figures)
      if (f.experiment == experiment)
        return fmt::format(
            "<figure><img class=\"figure\" alt=\"{}\" src=\"data:image/svg+xml;base64,{}\">"
            "<figcaption>{} (<code>{}</code>)</figcaption></figure>",
            escape(f.title), base64(f.svg), escape(f.title), f.file);
    return std::string();
  };

  if (const auto names = tasks_in(rows, "fig4"); !names.empty()) {
    const std::set<int> ns = values_of(tallies, "fig4", false);
    std::vector<std::string> head = {"task", "method"};
    for (const int n : ns)
      head.push_back(std::to_string(n));
    std::vector<std::vector<std::string>> cells;
    for (const std::string& task : names) {
      for (const std::string& m : kFig4Methods) {
        std::vector<std::string> line = {task, m};
        bool any = false;
        for (const int n : ns) {
          const auto it = tallies.find({"fig4", task, m, 0, n});
          any = any || it != tallies.end();
          line.push_back(it == tallies.end() ? "–" : percent(it->second.rate()));
          if (m == "ours" && it != tallies.end() && it->second.rate() < kPaperFig4Claim)
            differences.push_back(fmt::format(
                "fig4: ours on {} at {} objects: {:.0f} % (the paper: above 90 %; {:.0f} points "
                "below)",
                task, n, it->second.rate(), kPaperFig4Claim - it->second.rate()));
        }
        if (any)
          cells.push_back(std::move(line));
      }
    }
    body += "<h2>Fig. 4 — planning success, ours against behaviour cloning</h2>" + figure("fig4") +
            "<p>Success (%) per basic task and object count. The paper gives Fig. 4 as a plot; "
            "its text claims ours stays above 90 % up to nine objects. ours-physics (evaluate "
            "--physics): the same domains and problems, every step run in MuJoCo and the goal "
            "read off the settled scene.</p>" +
            table(head, cells);
  }

  if (const Fig5Setting setting = fig5_setting(rows); setting.validation > 0) {
    const auto by = searches(rows, setting);
    std::vector<std::vector<std::string>> cells;
    for (const tasks::TaskInfo& t : tasks::task_list()) {
      std::vector<std::string> line = {t.name};
      std::map<std::string, QueryStats> st;
      bool any = false;
      for (const std::string& m : kFig5Methods) {
        const auto it = by.find({t.name, m});
        st[m] = it == by.end() ? QueryStats{} : query_stats(it->second);
        any = any || it != by.end();
        if (std::isnan(st[m].mean)) {
          line.push_back("–");
          continue;
        }
        line.push_back(m == "rib"
                           ? fmt::format("{:.0f} ± {:.0f} ({:.0f} posed; {}/{} solved)", st[m].mean,
                                         st[m].sd, st[m].posed, st[m].solved, st[m].runs)
                           : fmt::format("{:.0f} ({:.0f} posed{})", st[m].mean, st[m].posed,
                                         st[m].solved ? "" : "; failed"));
      }
      if (!any)
        continue;
      for (const char* m : {"contraction", "hill-climbing", "rib"}) {
        if (std::isnan(st["ours"].mean) || std::isnan(st[m].mean))
          continue;
        if (st[m].solved == 0)
          differences.push_back(
              fmt::format("fig5: {} finds no domain on {} ({}); the paper's baselines find one", m,
                          t.name, by.at({t.name, m}).front()->at("reason").get<std::string>()));
        else if (st["ours"].mean >= st[m].mean)
          differences.push_back(fmt::format(
              "fig5: ours spends {:.0f} queries on {}, not fewer than {} ({:.0f}); the paper: "
              "drastically fewer",
              st["ours"].mean, t.name, m, st[m].mean));
      }
      cells.push_back(std::move(line));
    }
    body +=
        "<h2>Fig. 5 — motion-planner queries of the domain search</h2>" + figure("fig5") +
        "<p>Queries counted as the paper does (posed + answered from the exact memo), the posed "
        "ones beside. RIB is run from " +
        std::to_string(results.protocol.value("rib_seeds", 0)) +
        " seeds (mean ± standard deviation). The paper gives Fig. 5 as a plot only: ours "
        "\"drastically lowers\" the queries, less so on the composed tasks.</p>" +
        table({"task", "ours", "contraction", "hill-climbing", "rib"}, cells);
  }

  if (const auto names = tasks_in(rows, "fig6"); !names.empty()) {
    const std::set<int> qs = values_of(tallies, "fig6", true);
    std::vector<std::string> head = {"task"};
    for (const int q : qs)
      head.push_back("|Q_v| = " + std::to_string(q));
    std::vector<std::vector<std::string>> cells;
    for (const std::string& task : names) {
      std::vector<std::string> line = {task};
      double last = kNaN;
      for (const int q : qs) {
        const Tally total = sum_matching(tallies, [&](const Key& k) {
          return std::get<0>(k) == "fig6" && std::get<1>(k) == task && std::get<3>(k) == q;
        });
        line.push_back(percent(total.rate()));
        last = total.rate();
      }
      if (!std::isnan(last) && last < 100)
        differences.push_back(fmt::format(
            "fig6: {} reaches {:.0f} % with the largest |Q_v| ({}); the paper: five validation "
            "problems suffice",
            task, last, *qs.rbegin()));
      cells.push_back(std::move(line));
    }
    body += "<h2>Fig. 6 — success against |Q_v|</h2>" + figure("fig6") +
            "<p>Success (%) on fresh problems of every object count of the domain found with |Q_v| "
            "validation problems. The paper: one or two suffice for many tasks, five for all.</p>" +
            table(head, cells);
  }

  if (const auto names = tasks_in(rows, "table1"); !names.empty()) {
    const std::set<int> ns = values_of(tallies, "table1", false);
    std::vector<std::string> head = {"task", ""};
    for (const int n : ns)
      head.push_back(std::to_string(n));
    std::vector<std::vector<std::string>> cells;
    for (const std::string& task : names) {
      std::vector<std::string> ours = {task, "ours"}, paper = {"", "paper"},
                               physical = {"", "ours-physics"};
      bool any_physical = false;
      for (const int n : ns) {
        const auto physical_it = tallies.find({"table1", task, "ours-physics", 0, n});
        any_physical = any_physical || physical_it != tallies.end();
        physical.push_back(physical_it == tallies.end() ? "–"
                                                        : percent(physical_it->second.rate()));
        const auto it = tallies.find({"table1", task, "ours", 0, n});
        const double rate = it == tallies.end() ? kNaN : it->second.rate();
        ours.push_back(percent(rate));
        double published = kNaN;
        for (const PaperTable1Row& p : paper_table1())
          if (p.task == task && n >= 3 && n - 3 < static_cast<int>(p.success.size()))
            published = p.success[static_cast<std::size_t>(n - 3)];
        paper.push_back(percent(published));
        if (!std::isnan(rate) && !std::isnan(published) && std::abs(rate - published) >= 10)
          differences.push_back(
              fmt::format("table1: {} at {} objects: {:.0f} % against the "
                          "paper's {:.0f} % ({:+.0f} points)",
                          task, n, rate, published, rate - published));
      }
      cells.push_back(std::move(ours));
      if (any_physical)
        cells.push_back(std::move(physical));
      // A task the paper does not have (a task file) has no published row.
      if (std::any_of(paper_table1().begin(), paper_table1().end(),
                      [&](const PaperTable1Row& p) { return p.task == task; }))
        cells.push_back(std::move(paper));
    }
    body += "<h2>Table I — composed tasks</h2>" + figure("table1") +
            "<p>Success (%) of the domain Algorithm 1 infers from one demonstration, next to the "
            "paper's Table I (tasks the paper does not have, from task files, have no paper "
            "row).</p>" +
            table(head, cells);
  }

  if (const auto names = tasks_in(rows, "scale"); !names.empty()) {
    const std::set<int> ns = values_of(tallies, "scale", false);
    const std::string bc = first_bc(tallies, "scale");
    std::vector<std::vector<std::string>> cells;
    for (const std::string& task : names)
      for (const int n : ns) {
        const auto o = tallies.find({"scale", task, "ours", 0, n});
        const auto b = tallies.find({"scale", task, bc, 0, n});
        if (o == tallies.end() && b == tallies.end())
          continue;
        const auto mean_time = [](const Tally& t) {
          return fmt::format("{:.2f}", t.tried ? t.time_s / t.tried : 0.0);
        };
        cells.push_back({task, std::to_string(n),
                         o == tallies.end() ? "–" : percent(o->second.rate()),
                         o == tallies.end() ? "–" : mean_time(o->second),
                         b == tallies.end() ? "–" : percent(b->second.rate()),
                         b == tallies.end() ? "–" : mean_time(b->second)});
      }
    std::string limits;
    for (const tasks::TaskInfo& t : tasks::task_list())
      if (t.kind == "basic" && t.max_objects < *ns.rbegin())
        limits += fmt::format("<li>{} stops at {} objects: {}</li>", t.name, t.max_objects,
                              escape(t.limit_reason));
    // Which BC baseline fig4 found best, over all its problems, against the one scale ran.
    std::string best;
    double best_rate = -1;
    for (const std::string& m : kFig4Methods) {
      const Tally total = sum_matching(tallies, [&](const Key& k) {
        return std::get<0>(k) == "fig4" && std::get<2>(k) == m && m.rfind("bc-", 0) == 0;
      });
      if (total.tried > 0 && total.rate() > best_rate) {
        best = m;
        best_rate = total.rate();
      }
    }
    std::string best_note;
    if (!best.empty())
      best_note =
          fmt::format(" In fig4 the best BC baseline over all problems is {} ({:.1f} %){}.", best,
                      best_rate, best == bc ? "" : "; scale ran " + bc + " (--scale-bc)");
    body += "<h2>Scale — beyond nine objects</h2>" + figure("scale") +
            "<p>Not in the paper. Success (%) and mean time per problem (s)." + escape(best_note) +
            "</p>" +
            table({"task", "objects", "ours", "ours s/problem", bc, bc + " s/problem"}, cells) +
            (limits.empty() ? "" : "<ul>" + limits + "</ul>");
  }

  if (const auto names = tasks_in(rows, "demos"); !names.empty()) {
    // The demos searches: "search/<task>/ours/q<v>/n<size>/r<k>".
    std::map<std::string, std::vector<const Json*>> by_task;
    std::map<int, std::pair<int, int>> by_size;  // size -> (found, runs)
    for (const Json& r : rows) {
      if (r["kind"] != "search" || r["method"] != "ours")
        continue;
      const std::string key = r["cell"];
      const auto parts = [&] {
        std::vector<std::string> out;
        std::size_t from = 0;
        for (std::size_t to; (to = key.find('/', from)) != std::string::npos; from = to + 1)
          out.push_back(key.substr(from, to - from));
        out.push_back(key.substr(from));
        return out;
      }();
      if (parts.size() != 6 || parts[4].rfind('n', 0) != 0 || parts[5].rfind('r', 0) != 0)
        continue;
      by_task[r["task"]].push_back(&r);
      auto& [found, runs] = by_size[r["objects"].get<int>()];
      found += r["success"].get<bool>();
      ++runs;
    }
    std::vector<std::vector<std::string>> cells;
    int all_runs = 0, all_found = 0;
    Tally at_paper_max, at_largest;
    const auto rate = [](const Tally& t) {
      return t.tried ? fmt::format("{}/{} ({} %)", t.solved, t.tried, percent(t.rate())) : "–";
    };
    for (const std::string& task : names) {
      const std::vector<const Json*>& runs = by_task[task];
      int found = 0, refined = 0;
      double q_refined = 0, q_plain = 0;
      int n_refined = 0, n_plain = 0;
      for (const Json* r : runs) {
        if (!(*r)["success"].get<bool>())
          continue;
        ++found;
        const bool was_refined =
            r->contains("dropped_preconditions") && !(*r)["dropped_preconditions"].empty();
        refined += was_refined;
        (was_refined ? q_refined : q_plain) += (*r)["motion_queries"].get<double>();
        ++(was_refined ? n_refined : n_plain);
      }
      all_runs += static_cast<int>(runs.size());
      all_found += found;
      const tasks::TaskInfo& info = tasks::find_task(task);
      const auto fresh = [&](int objects) {
        return sum_matching(tallies, [&](const Key& k) {
          return std::get<0>(k) == "demos" && std::get<1>(k) == task && std::get<4>(k) == objects;
        });
      };
      const Tally nine = fresh(info.paper_max_objects);
      const Tally largest =
          info.max_objects > info.paper_max_objects ? fresh(info.max_objects) : nine;
      at_paper_max.tried += nine.tried;
      at_paper_max.solved += nine.solved;
      at_largest.tried += largest.tried;
      at_largest.solved += largest.solved;
      double queries = 0;
      for (const Json* r : runs)
        queries += (*r)["motion_queries"].get<double>();
      cells.push_back(
          {task, fmt::format("{}/{}", found, runs.size()), std::to_string(refined), rate(nine),
           fmt::format("{} at {}", rate(largest), info.max_objects),
           runs.empty() ? "–" : fmt::format("{:.0f}", queries / static_cast<double>(runs.size())),
           n_refined && n_plain && q_plain > 0
               ? fmt::format("{:.2f}", (q_refined / n_refined) / (q_plain / n_plain))
               : "–"});
    }
    cells.push_back({"all", fmt::format("{}/{}", all_found, all_runs), "", rate(at_paper_max),
                     rate(at_largest), "", ""});
    std::vector<std::string> size_head = {"demonstration size"};
    std::vector<std::string> size_line = {"domains found"};
    for (const auto& [n, fr] : by_size) {
      size_head.push_back(std::to_string(n));
      size_line.push_back(fmt::format("{}/{}", fr.first, fr.second));
    }
    body +=
        "<h2>Demos — one demonstration of every size</h2><p>Not in the paper (issue 23). Each "
        "task is inferred from one demonstration of each size, " +
        std::to_string(results.protocol.value("demos_per_size", 0)) +
        " seeds per size, with the precondition refinement (protocol: refine = " +
        escape(results.protocol.value("refine", std::string("?"))) +
        "); each domain found solves fresh problems at the paper's largest size and at the "
        "task's own. The targets: a domain in at least 98 % of the runs, and at least 95 % of the "
        "fresh problems solved at both sizes. \"refined\": runs whose domain came from the "
        "refinement; the last column is their mean queries over those of the runs that needed "
        "none (the target: at most 1.5).</p>" +
        table({"task", "domains found", "refined", "fresh at 9", "fresh at the largest size",
               "queries per search", "refined / unrefined queries"},
              cells) +
        table(size_head, {size_line});
  }

  // Runs: wall time and the cell time of each experiment.
  std::string runs;
  double wall = 0;
  for (const Json& run : results.runs) {
    wall += run.value("wall_s", 0.0);
    std::string per;
    if (run.contains("cell_seconds") && run["cell_seconds"].is_object())
      for (const auto& [e, s] : run["cell_seconds"].items())
        per += fmt::format("{} {:.0f} s; ", e, s.is_number() ? s.get<double>() : 0.0);
    runs += fmt::format(
        "<li>{}: {:.0f} s wall, {} cells, {} process(es) × {} thread(s){}; cell "
        "time by experiment: {}</li>",
        escape(run.value("started", std::string())), run.value("wall_s", 0.0),
        run.value("cells_run", 0), run.value("processes", 1), run.value("threads", 1),
        run.value("interrupted", false) ? ", interrupted" : "", escape(per));
  }
  std::string diff = "<ul>";
  for (const std::string& d : differences)
    diff += "<li>" + escape(d) + "</li>";
  diff += differences.empty() ? "<li>none: every number the paper gives is met</li></ul>" : "</ul>";

  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
      "<title>domain-infer evaluation</title><style>"
      "body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222}"
      "table{border-collapse:collapse;margin:1em 0;font-size:13px}"
      "td,th{border:1px solid #ccc;padding:3px 6px;text-align:right}"
      "td:first-child,th:first-child{text-align:left}img.figure{max-width:100%;border:1px solid "
      "#eee}pre{background:#f6f6f6;padding:8px;font-size:12px;white-space:pre-wrap}</style></"
      "head><body>"
      "<h1>domain-infer evaluation</h1>";
  html += fmt::format(
      "<p>The protocol of Section V-D of Huang et al., run by <code>{}</code>.</p>"
      "<ul><li>domain-infer {}</li><li>machine: {}</li><li>built with: {}</li>"
      "<li>wall time: {:.0f} s over {} run(s)</li><li>rows: {}</li></ul>"
      "<h3>Runs</h3><ul>{}</ul>"
      "<h3>Where ours differs from the paper</h3>{}"
      "<h3>Protocol and seeds</h3><p>Test problem seeds, the demonstration's and Q_v's are "
      "disjoint from the seeds the estimators and policies were trained on (generator seeds below "
      "100) and from every benchmark's.</p><pre>{}</pre>",
      escape(context.command), escape(context.version), escape(context.machine),
      escape(context.versions), wall, results.runs.size(), rows.size(), runs, diff,
      escape(results.protocol.dump()));
  html += body;
  html +=
      "<script>window.addEventListener('load',function(){var i=document.images,ok=0;"
      "for(var k=0;k<i.length;k++)if(i[k].complete&&i[k].naturalWidth>0)ok++;"
      "document.body.setAttribute('data-figures-loaded',ok+'/'+i.length);});</script>"
      "</body></html>\n";
  return html;
}

}  // namespace di::experiments
