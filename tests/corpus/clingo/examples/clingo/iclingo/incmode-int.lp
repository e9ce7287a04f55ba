#include <incmode>.
