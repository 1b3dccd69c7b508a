# The learning layer through its public (libtorch-free) headers.
di_add_test(learning_test SOURCES scene_graph_test.cpp dataset_test.cpp relevance_model_test.cpp
            policy_rollout_test.cpp policy_features_test.cpp bc_policy_test.cpp
            prior_training_test.cpp LIBS di_learning)
# GATConv itself (learning/nn.h, internal: includes libtorch): forward and gradient checks.
di_add_test(gat_test SOURCES gat_test.cpp LIBS di_learning_nn)
# The shipped precondition prior against the count of the estimators' training set, made again
# (270 oracle solves).
di_add_test(prior_reproduction_test SOURCES prior_reproduction_test.cpp LIBS di_learning
            LABEL slow)
