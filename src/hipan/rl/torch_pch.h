// the precompiled header of the torch-using translation units
#pragma once
#include <torch/torch.h>
