#pragma once
// A header of layer "lower" (tests/layering: the checker must reject upper's include of it).
