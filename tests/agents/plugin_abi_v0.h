/* A frozen stand-in for an older plugin ABI header (version 0: no flags, no sensors), so
 * that the tests can build a plugin "against an older header" and check it is refused. */
#ifndef LOOPBENCH_TEST_PLUGIN_ABI_V0_H_
#define LOOPBENCH_TEST_PLUGIN_ABI_V0_H_
#include <stdint.h>
#define LOOPBENCH_AGENT_ABI_VERSION 0
#define LOOPBENCH_AGENT_EXPORT __attribute__((visibility("default")))
typedef struct loopbench_agent_api_v0 {
  uint32_t struct_size;
  uint32_t abi_version;
  const char* name;
  int (*create)(const char* config, void** out_instance, char* err, int32_t err_size);
  void (*destroy)(void* instance);
  int (*reset)(void* instance, uint64_t seed, char* err, int32_t err_size);
  int (*step)(void* instance, const void* observation, void* out, char* err, int32_t err_size);
} loopbench_agent_api_v0;
#endif
