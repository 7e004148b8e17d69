#pragma once

// C callbacks that IDA calls; they forward to the DaeSystem and never let exceptions escape

#include <ida/ida.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>
#include <sundials/sundials_types.h>

#include <string>
#include <vector>

#include "bondsim/dae/dae_system.h"

namespace bondsim::dae::detail {

/// Warnings kept per run; later ones are counted but not stored.
inline constexpr std::size_t kMaxWarnings = 20;

/// State shared between the session and the callbacks (IDA's user data).
struct CallbackContext {
  DaeSystem* system = nullptr;             ///< the model
  std::size_t size = 0;                    ///< N
  std::vector<sunindextype> columnStarts;  ///< CSC pattern in SUNDIALS index type
  std::vector<sunindextype> rowIndices;    ///< CSC pattern in SUNDIALS index type
  std::string idaMessage;                  ///< last error text reported by IDA
  std::vector<std::string> idaWarnings;    ///< warnings reported by IDA (at most kMaxWarnings)
  std::string callbackFailure;             ///< first failure inside a user callback
  double callbackFailureTime = 0.0;        ///< time of callbackFailure [s]
  std::vector<double> relativeTolerances;  ///< per unknown rtol, for errorWeightCallback
  std::vector<double> absoluteTolerances;  ///< per unknown atol, for errorWeightCallback

  /// Remembers the first callback failure (later ones are consequences).
  void recordFailure(double t, std::string what);
};

/// IDAResFn: r = F(t, w, w'); returns 1 for non-finite residuals, -1 if the model threw.
int residualCallback(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* userData);

/// IDALsJacFn: fills the CSC matrix with dF/dw + cj dF/dw' in the system's pattern.
int jacobianCallback(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector r,
                     SUNMatrix jac, void* userData, N_Vector tmp1, N_Vector tmp2, N_Vector tmp3);

/// IDARootFn: g(t, w, w').
int rootCallback(sunrealtype t, N_Vector y, N_Vector yp, sunrealtype* g, void* userData);

/// IDAEwtFn: ewt_i = 1 / (rtol_i |w_i| + atol_i) from the context's per-unknown tolerances;
/// returns -1 where a weight is not positive and finite (a non-finite w).
int errorWeightCallback(N_Vector y, N_Vector ewt, void* userData);

/// IDAErrHandlerFn: keeps IDA's messages for SolverError instead of printing them.
void errorHandler(int errorCode, const char* module, const char* function, char* message,
                  void* userData);

}  // namespace bondsim::dae::detail
