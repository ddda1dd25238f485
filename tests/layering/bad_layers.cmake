# Two layers, upper linking nothing: both of upper.cpp's includes are findings.
set(LAYERS lower upper)
set(DIR_lower lower)
set(DEPS_lower)
set(CLOSURE_lower lower)
set(DIR_upper upper)
set(DEPS_upper)
set(CLOSURE_upper upper)
