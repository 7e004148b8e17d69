#pragma once

#include <vector>

namespace bondsim::dae {

/// How the Newton iteration matrix dF/dw + cj dF/dw' is formed and factored.
enum class JacobianMode {
  kAnalyticSparseKlu,        ///< the system's sparse Jacobian, factored by KLU
  kDenseDifferenceQuotient,  ///< IDA's dense difference quotients (benchmark / fallback)
};

/// Settings of one IDA run; all times in seconds of model time.
struct SolverOptions {
  double startTime = 0.0;           ///< t0 [s]
  double endTime = 1.0;             ///< stop time, reached exactly [s]
  double outputInterval = 0.01;     ///< output every h [s]; outputs at t0 + k*h and at endTime
  double maxStep = 0.0;             ///< largest internal step [s]; 0 = unlimited
  double initialStep = 0.0;         ///< first step [s]; 0 = IDA's estimate
  double relativeTolerance = 1e-6;  ///< rtol [-]
  double absoluteTolerance = 1e-8;  ///< atol, same for all unknowns [unit of w]
  /// Per-unknown atol (length N) replacing absoluteTolerance when not empty [unit of w_i].
  std::vector<double> absoluteTolerancePerUnknown;
  bool suppressAlgebraicErrorTest = false;  ///< IDASetSuppressAlg (useful for index-2 systems)
  JacobianMode jacobian = JacobianMode::kAnalyticSparseKlu;  ///< linear algebra
  int maxOrder = 5;                                          ///< largest BDF order, 1..5
  long maxStepsPerOutput = 5000;               ///< internal steps allowed between two outputs
  bool computeConsistentInitialValues = true;  ///< IDACalcIC(IDA_YA_YDP_INIT) at the start
  /// Also report a row just before and one just after each event, both at the event time.
  bool eventRows = false;
  /// Keep running through a NaN or an infinity in a state or an output row; off, simulate()
  /// throws NonfiniteValueError (bondsim/dae/nonfinite_check.h) naming the value and time.
  bool allowNonfinite = false;

  /// Throws SolverError if a value is out of range (the message names the field).
  void validate() const;
};

}  // namespace bondsim::dae
