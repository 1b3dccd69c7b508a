// The metadata of a model file (relevance-model@1): written and read through the checked readers,
// apart from the networks so that it builds without libtorch (the fuzz build).
#include "learning/model_metadata.h"

#include <fmt/format.h>

#include <limits>
#include <type_traits>

#include "core/error.h"
#include "core/input_limits.h"

namespace di::learning {

namespace {

constexpr const char* kModelKind = "relevance-model";
constexpr int kModelVersion = 1;

Json layout_json(const FeatureLayout& layout) {
  return {{"node_features", layout.node_feature_names()},
          {"edge_features", layout.edge_feature_names()}};
}

}  // namespace

Json signature_json(const tamp::Signature& signature) {
  auto elements = [](const std::vector<tamp::ElementSignature>& v) {
    Json out = Json::array();
    for (const auto& e : v)
      out.push_back({{"name", e.name}, {"parameters", e.parameter_types}});
    return out;
  };
  Json types = Json::array();
  for (const pddl::Type& t : signature.types.types)
    types.push_back(
        {{"name", t.name},
         {"parent", t.parent < 0
                        ? std::string()
                        : signature.types.types[static_cast<std::size_t>(t.parent)].name}});
  return {{"types", std::move(types)},
          {"predicates", elements(signature.predicates)},
          {"actions", elements(signature.actions)}};
}

void check_hyperparameters(const Hyperparameters& h, const std::string& where) {
  auto positive = [&](int v, const char* name, int max) {
    if (v < 1 || v > max)
      throw InputError(fmt::format("{}: {} must be 1 to {}, not {}", where, name, max, v));
  };
  positive(h.layers, "layers", 8);
  positive(h.hidden, "hidden", 1024);
  positive(h.heads, "heads", 32);
  positive(h.mlp_hidden, "mlp_hidden", 4096);
  positive(h.epochs, "epochs", 100000);
  positive(h.patience, "patience", 100000);
  positive(h.batch_size, "batch_size", 100000);
  if (!(h.dropout >= 0 && h.dropout < 1))
    throw InputError(fmt::format("{}: dropout must be in [0, 1)", where));
  if (!(h.learning_rate > 0 && h.learning_rate < 10))
    throw InputError(fmt::format("{}: learning_rate must be in (0, 10)", where));
  if (!(h.min_delta >= 0 && h.min_delta < 1))
    throw InputError(fmt::format("{}: min_delta must be in [0, 1)", where));
  if (!(h.weight_decay >= 0 && h.weight_decay < 1))
    throw InputError(fmt::format("{}: weight_decay must be in [0, 1)", where));
  if (!(h.held_out > 0 && h.held_out < 1))
    throw InputError(fmt::format("{}: held_out must be in (0, 1)", where));
}

std::size_t training_memory_estimate(const Hyperparameters& h, int node_features, int edge_features,
                                     int encoders) {
  const double channels = static_cast<double>(h.heads) * h.hidden;
  const double gat = static_cast<double>(node_features) * channels +
                     (h.layers - 1) * channels * channels +
                     h.layers * (static_cast<double>(edge_features) + 4) * channels;
  const double mlp = (4.0 * h.hidden + 64) * h.mlp_hidden;
  const double parameters = encoders * (gat + mlp);
  const double bytes = parameters * sizeof(float) * 5;
  return bytes >= 1e18 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(bytes);
}

void check_training_memory(const Hyperparameters& h, int node_features, int edge_features,
                           int encoders, const std::string& what) {
  check_memory_estimate(training_memory_estimate(h, node_features, edge_features, encoders),
                        fmt::format("{}: networks of {} layer(s) of {} heads x {} channels", what,
                                    h.layers, h.heads, h.hidden));
}

namespace {

// The fields of each record with their JSON names: one list serves writing and reading.
constexpr auto hyperparameter_fields = [](auto& h, auto&& visit) {
  visit("layers", h.layers);
  visit("hidden", h.hidden);
  visit("heads", h.heads);
  visit("mlp_hidden", h.mlp_hidden);
  visit("dropout", h.dropout);
  visit("epochs", h.epochs);
  visit("patience", h.patience);
  visit("batch_size", h.batch_size);
  visit("learning_rate", h.learning_rate);
  visit("held_out", h.held_out);
  visit("min_delta", h.min_delta);
  visit("weight_decay", h.weight_decay);
};
constexpr auto report_fields = [](auto& r, auto&& visit) {
  visit("epoch", r.epoch);
  visit("train_loss", r.train_loss);
  visit("held_out_loss", r.held_out_loss);
  visit("held_out_accuracy", r.held_out_accuracy);
  visit("held_out_exact", r.held_out_exact);
};

template <class T, class Fields>
Json fields_json(const T& record, const Fields& fields) {
  Json out = Json::object();
  fields(record, [&](const char* key, const auto& value) { out[key] = value; });
  return out;
}

// Each field through the checked readers (an integer field must hold an integer), named
// `where.key` in errors.
template <class T, class Fields>
T fields_from(const Json& j, const std::string& where, const Fields& fields) {
  T record;
  fields(record, [&](const char* key, auto& value) {
    const Json& member = field::member(j, key, where);
    if constexpr (std::is_integral_v<std::decay_t<decltype(value)>>)
      value = field::integer(member, where + "." + key);
    else
      value = field::number(member, where + "." + key);
  });
  return record;
}

Hyperparameters hyperparameters_from(const Json& j, const std::string& where) {
  auto h = fields_from<Hyperparameters>(j, where, hyperparameter_fields);
  check_hyperparameters(h, where);
  return h;
}

EpochReport report_from(const Json& j, const std::string& where) {
  return fields_from<EpochReport>(j, where, report_fields);
}

Json report_json(const EpochReport& r) {
  return fields_json(r, report_fields);
}

}  // namespace

Json to_json(const Hyperparameters& h) {
  return fields_json(h, hyperparameter_fields);
}

Json to_json(const TrainingSummary& s) {
  return {{"train_problems", s.train_problems},
          {"held_out_problems", s.held_out_problems},
          {"epochs", s.epochs},
          {"best_epoch", s.best_epoch},
          {"best", report_json(s.best)}};
}

namespace {

constexpr const char* kPolicyKind = "bc-policy";
constexpr int kPolicyVersion = 1;

// "hyperparameters", "seed" and "training", after the fields of `head`.
Json with_training_fields(Json head, const ModelMetadata& m) {
  head["hyperparameters"] = to_json(m.hyperparameters);
  head["seed"] = m.seed;
  head["training"] = to_json(m.summary);
  if (m.dataset)
    head["dataset"] = to_json(*m.dataset);
  return head;
}

Json layout_json(const PolicyLayout& layout) {
  return {{"node_features", layout.node_feature_names()},
          {"edge_features", layout.edge_feature_names()}};
}

// Throws unless the meta's signature is this program's.
void check_signature(const Json& meta, const tamp::Signature& signature, const std::string& source,
                     const std::string& what, const std::string& retrain) {
  if (field::member(meta, "signature", source + ": meta") != signature_json(signature))
    throw InputError(fmt::format(
        "{}: the {} was trained for another vocabulary (its predicates, actions or types differ "
        "from this program's); {}",
        source, what, retrain));
}

}  // namespace

Json model_metadata_json(const FeatureLayout& layout, const ModelMetadata& m) {
  return with_training_fields({{"format", format_tag(kModelKind, kModelVersion)},
                               {"signature", signature_json(layout.signature())},
                               {"layout", layout_json(layout)}},
                              m);
}

Json policy_metadata_json(const tamp::Signature& signature, const PolicyMetadata& m) {
  const FeatureLayout logical(signature);
  return with_training_fields({{"format", format_tag(kPolicyKind, kPolicyVersion)},
                               {"task", m.task},
                               {"features", to_string(m.features)},
                               {"signature", signature_json(signature)},
                               {"layout", layout_json(PolicyLayout(logical, m.features))}},
                              m.training);
}

PolicyMetadata read_policy_metadata(const Json& meta, const tamp::Signature& signature,
                                    const std::string& source) {
  return with_file_located(source, [&] {
    const std::string where = source + ": meta";
    check_format(meta, kPolicyKind, kPolicyVersion, where);
    check_signature(meta, signature, source, "policy",
                    "train it again with `domain-infer bc train`");
    PolicyMetadata m;
    m.task = field::text(field::member(meta, "task", where), where + ".task");
    m.features = parse_policy_features(
        field::text(field::member(meta, "features", where), where + ".features"));
    if (field::member(meta, "layout", where) !=
        layout_json(PolicyLayout(FeatureLayout(signature), m.features)))
      throw InputError(
          fmt::format("{}: the policy's feature layout differs from this program's", source));
    m.training = read_training_fields(meta, source);
    return m;
  });
}

ModelMetadata read_model_metadata(const Json& meta, const tamp::Signature& signature,
                                  const std::string& source) {
  return with_file_located(source, [&] {
    check_format(meta, kModelKind, kModelVersion, source + ": meta");
    check_signature(meta, signature, source, "model", "retrain it with `domain-infer train`");
    if (field::member(meta, "layout", source + ": meta") != layout_json(FeatureLayout(signature)))
      throw InputError(
          fmt::format("{}: the model's feature layout differs from this program's", source));
    return read_training_fields(meta, source);
  });
}

ModelMetadata read_training_fields(const Json& meta, const std::string& source) {
  ModelMetadata m;
  m.hyperparameters = hyperparameters_from(
      field::member(meta, "hyperparameters", source + ": meta"), source + ": hyperparameters");
  const Json& seed = field::member(meta, "seed", source + ": meta");
  if (!seed.is_number_unsigned())
    field::fail(source + ": meta.seed", "expected a non-negative integer");
  m.seed = seed.get<std::uint64_t>();
  const Json& training = field::member(meta, "training", source + ": meta");
  const std::string tw = source + ": meta.training";
  m.summary.train_problems =
      field::integer(field::member(training, "train_problems", tw), tw + ".train_problems");
  m.summary.held_out_problems =
      field::integer(field::member(training, "held_out_problems", tw), tw + ".held_out_problems");
  m.summary.epochs = field::integer(field::member(training, "epochs", tw), tw + ".epochs");
  m.summary.best_epoch =
      field::integer(field::member(training, "best_epoch", tw), tw + ".best_epoch");
  m.summary.best = report_from(field::member(training, "best", tw), tw + ".best");
  if (const auto dataset = JsonField::described(meta, source + ": meta").optional("dataset"))
    m.dataset = dataset_options_from(*dataset);
  return m;
}

}  // namespace di::learning
