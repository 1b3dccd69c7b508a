// The shipped precondition prior is what the documented commands make (docs/refinement.md): the
// estimators' training set, counted again, gives the file byte for byte.
#include <gtest/gtest.h>

#include "core/files.h"
#include "core/json.h"
#include "inference/precondition_prior.h"
#include "learning/dataset.h"
#include "learning/prior_training.h"
#include "tamp/vocabulary.h"

namespace di::learning {
namespace {

TEST(PriorReproduction, TheShippedPriorIsTheCountOfTheShippedTrainingSet) {
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  DatasetOptions o;  // domain-infer dataset --per-task 30 --objects 2-4 --seed 0
  o.per_task = 30;
  o.min_objects = 2;
  o.max_objects = 4;
  o.seed = 0;
  const Dataset dataset = generate_dataset(tamp::Vocabulary::standard(), o);
  const Json counted = inference::precondition_prior_to_json(
      count_precondition_prior(dataset, signature), signature);
  const std::string shipped = read_file(inference::default_precondition_prior_path());
  EXPECT_EQ(counted.dump(1) + "\n", shipped);
}

}  // namespace
}  // namespace di::learning
