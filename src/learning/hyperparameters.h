// The estimators' hyperparameters and the figures of one training epoch: plain values shared by
// the learning layer and its libtorch backend (learning/backend.h).
#pragma once

namespace di::learning {

struct Hyperparameters {
  int layers = 2;   // GATConv layers per encoder
  int hidden = 32;  // channels per head
  int heads = 4;
  int mlp_hidden = 64;
  double dropout = 0.1;  // on the attention coefficients
  int epochs = 100;      // at most
  // Early stopping: an epoch improves when its held-out loss is below the best so far minus
  // min_delta; training stops after `patience` epochs without an improvement. The labels are
  // separable, so the loss would otherwise creep towards 0 for hundreds of epochs, saturating the
  // scores and spending minutes for nothing.
  int patience = 10;
  double min_delta = 1e-3;
  int batch_size = 32;
  double learning_rate = 3e-3;
  double weight_decay = 1e-4;  // L2, in Adam
  double held_out = 0.2;       // fraction of the problems held out for early stopping
  bool operator==(const Hyperparameters&) const = default;
};

struct EpochReport {
  int epoch = 0;
  double train_loss = 0;
  double held_out_loss = 0;
  double held_out_accuracy = 0;  // elements whose thresholded score equals the label
  double held_out_exact = 0;     // samples whose ω_top (u > 0.5) equals the labelled set
  bool operator==(const EpochReport&) const = default;
};

}  // namespace di::learning
