#pragma once
// Symbols of the kernel library that plugins (built with hidden visibility) link against.
#define CSF_API __attribute__((visibility("default")))
