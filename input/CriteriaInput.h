#pragma once
// [criteria] of a scenario: the evaluation window the criteria and peaks are read over
// (core/EvaluationWindow.h, ADR 0021), and the structural failures of the built model that end an
// impact window.
#include "input/TomlReader.h"

namespace legsim {

struct Model;
// After every element is built: the failures are found among the model's elements.
void readCriteria(const TomlReader& root, Model& model);

}  // namespace legsim
