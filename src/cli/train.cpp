// domain-infer train: the relevance estimators from a dataset@1 file, written as a model file.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/timer.h"
#include "learning/relevance_model.h"
#include "tamp/vocabulary.h"

namespace di::cli {

namespace {

struct TrainFlags {
  std::string dataset;
  std::string output;
  std::uint64_t seed = 0;
  learning::Hyperparameters hyper;
  bool quiet = false;
  bool json = false;
};

int run_train(const TrainFlags& f) {
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  const learning::Dataset dataset = learning::load_dataset(f.dataset, signature);
  learning::TrainOptions options;
  options.hyperparameters = f.hyper;
  options.seed = f.seed;
  if (!f.quiet) {
    options.on_epoch = [](const learning::EpochReport& r) {
      fmt::print(stderr,
                 "epoch {:4}  train loss {:.4f}  held-out loss {:.4f}  accuracy {:.4f}  exact "
                 "{:.3f}\n",
                 r.epoch, r.train_loss, r.held_out_loss, r.held_out_accuracy, r.held_out_exact);
    };
  }
  const Stopwatch clock;
  const learning::RelevanceModel model =
      learning::train_relevance_model(dataset, signature, options);
  const double seconds = clock.seconds();
  model.save(f.output);
  const learning::TrainingSummary& s = model.summary();
  if (f.json) {
    Json out = learning::to_json(s);
    out["output"] = f.output;
    out["time_s"] = seconds;
    out["hyperparameters"] = learning::to_json(model.hyperparameters());
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print(
        "trained on {} problems ({} held out) in {:.1f} s, {} epochs; kept epoch {}: held-out "
        "loss {:.4f}, element accuracy {:.4f}, exact sets {:.3f} -> {}\n",
        s.train_problems, s.held_out_problems, seconds, s.epochs, s.best_epoch,
        s.best.held_out_loss, s.best.held_out_accuracy, s.best.held_out_exact, f.output);
  }
  return kExitSuccess;
}

}  // namespace

void add_train_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<TrainFlags>();
  CLI::App* cmd = app.add_subcommand(
      "train", "Train the predicate and action relevance estimators (GAT) on a dataset@1 file");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("--dataset", f->dataset, "dataset@1 file (domain-infer dataset)")->required();
  flags->output("-o,--output", f->output, "Model file to write")->required();
  flags->seed("--seed", f->seed, "Seed of the weights, the split and the batch order");
  // The ranges a model file's hyperparameters are held to when it is loaded.
  learning::Hyperparameters& h = f->hyper;
  flags->count("--epochs", h.epochs, 1, 100000, "Epochs at most");
  flags->count("--patience", h.patience, 1, 100000,
               "Epochs without a better held-out loss before stopping");
  flags->count("--layers", h.layers, 1, 8, "GATConv layers per encoder");
  flags->count("--hidden", h.hidden, 1, 1024, "Channels per attention head");
  flags->count("--heads", h.heads, 1, 32, "Attention heads");
  flags->count("--mlp-hidden", h.mlp_hidden, 1, 4096, "Width of the MLP");
  flags->number("--dropout", h.dropout, 0, 0.99, "Dropout on the attention coefficients");
  flags->number("--min-delta", h.min_delta, 0, 0.99,
                "Held-out loss decrease that counts as better");
  flags->number("--weight-decay", h.weight_decay, 0, 0.99, "L2 penalty in Adam");
  flags->count("--batch-size", h.batch_size, 1, 100000, "Samples per step");
  flags->number("--learning-rate", h.learning_rate, 1e-9, 9.99, "Adam's step size");
  flags->number("--held-out", h.held_out, 0.01, 0.99, "Fraction of the problems held out");
  cmd->add_flag("-q,--quiet", f->quiet, "No progress on stderr");
  flags->json(f->json);
  cmd->callback(
      [f, flags, &exit_code] { exit_code = guarded(*flags, [&] { return run_train(*f); }); });
}

}  // namespace di::cli
