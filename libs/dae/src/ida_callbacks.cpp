#include "ida_callbacks.h"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <span>

#include "number_format.h"

namespace bondsim::dae::detail {

namespace {

std::span<const double> view(N_Vector v, std::size_t n) {
  return {N_VGetArrayPointer(v), n};
}

std::span<double> viewMutable(N_Vector v, std::size_t n) {
  return {N_VGetArrayPointer(v), n};
}

std::string currentExceptionText() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown exception";
  }
}

}  // namespace

void CallbackContext::recordFailure(double t, std::string what) {
  if (!callbackFailure.empty()) return;
  callbackFailure = std::move(what);
  callbackFailureTime = t;
}

int residualCallback(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* userData) {
  auto& context = *static_cast<CallbackContext*>(userData);
  const std::size_t n = context.size;
  try {
    const auto out = viewMutable(r, n);
    context.system->residual(t, view(y, n), view(yp, n), out);
    // non-finite values: let IDA retry with a smaller step
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(out[i])) {
        context.recordFailure(t, "residual of equation '" + context.system->equationName(i) +
                                     "' is " + formatNumber(out[i]));
        return 1;
      }
    }
    return 0;
  } catch (...) {
    context.recordFailure(t, "residual threw: " + currentExceptionText());
    return -1;
  }
}

int jacobianCallback(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector,
                     SUNMatrix jac, void* userData, N_Vector, N_Vector, N_Vector) {
  auto& context = *static_cast<CallbackContext*>(userData);
  const std::size_t n = context.size;
  const std::size_t nnz = context.rowIndices.size();
  try {
    // IDA zeroes the matrix (indices too) before each call: restore the fixed pattern
    std::copy(context.columnStarts.begin(), context.columnStarts.end(), SM_INDEXPTRS_S(jac));
    std::copy(context.rowIndices.begin(), context.rowIndices.end(), SM_INDEXVALS_S(jac));
    const std::span<double> values(SM_DATA_S(jac), nnz);
    context.system->jacobian(t, view(y, n), view(yp, n), cj, values);
    for (std::size_t k = 0; k < nnz; ++k) {
      if (!std::isfinite(values[k])) {
        // name the entry: its column is the last start at or before k
        const auto col = static_cast<std::size_t>(std::upper_bound(context.columnStarts.begin(),
                                                                   context.columnStarts.end(),
                                                                   static_cast<sunindextype>(k)) -
                                                  context.columnStarts.begin() - 1);
        const auto row = static_cast<std::size_t>(context.rowIndices[k]);
        context.recordFailure(t, "Jacobian entry d(" + context.system->equationName(row) + ")/d(" +
                                     context.system->unknownName(col) + ") is " +
                                     formatNumber(values[k]));
        return 1;
      }
    }
    return 0;
  } catch (...) {
    context.recordFailure(t, "Jacobian threw: " + currentExceptionText());
    return -1;
  }
}

int rootCallback(sunrealtype t, N_Vector y, N_Vector yp, sunrealtype* g, void* userData) {
  auto& context = *static_cast<CallbackContext*>(userData);
  const std::size_t n = context.size;
  try {
    context.system->roots(t, view(y, n), view(yp, n),
                          std::span<double>(g, context.system->rootCount()));
    return 0;
  } catch (...) {
    context.recordFailure(t, "root function threw: " + currentExceptionText());
    return -1;
  }
}

int errorWeightCallback(N_Vector y, N_Vector ewt, void* userData) {
  const auto& context = *static_cast<CallbackContext*>(userData);
  const double* w = N_VGetArrayPointer(y);
  double* weight = N_VGetArrayPointer(ewt);
  for (std::size_t i = 0; i < context.size; ++i) {
    const double scale =
        context.relativeTolerances[i] * std::abs(w[i]) + context.absoluteTolerances[i];
    if (!(scale > 0.0) || !std::isfinite(scale)) return -1;
    weight[i] = 1.0 / scale;
  }
  return 0;
}

void errorHandler(int errorCode, const char*, const char* function, char* message, void* userData) {
  auto& context = *static_cast<CallbackContext*>(userData);
  std::string text = std::string(function ? function : "IDA") + ": " + (message ? message : "");
  if (errorCode == IDA_WARNING) {
    if (context.idaWarnings.size() < kMaxWarnings) context.idaWarnings.push_back(std::move(text));
  } else {
    context.idaMessage = std::move(text);
  }
}

}  // namespace bondsim::dae::detail
