// SPDX-License-Identifier: BSD-3-Clause
/* Guest instruction count for qemu-user (TCG plugin, QEMU 7.2 plugin API
 * version 1). Debian 12's qemu-user is built with plugin support but ships
 * neither the contrib plugins nor qemu-plugin.h, so the few declarations
 * used are written out here.
 *
 *   cc -shared -fPIC -O2 -o libqemu_insn_count.so qemu_insn_count.c
 *   qemu-aarch64 -L SYSROOT -plugin ./libqemu_insn_count.so -d plugin PROGRAM ...
 *
 * prints "insns N" at exit: every guest instruction executed, all threads
 * (each translated block adds its instruction count when it starts). */
#include <inttypes.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t;
struct qemu_plugin_tb;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS = 0 };

typedef void (*tb_trans_cb)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
typedef void (*vcpu_udata_cb)(unsigned int vcpu_index, void* userdata);
typedef void (*udata_cb)(qemu_plugin_id_t id, void* userdata);

void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, tb_trans_cb cb);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
void qemu_plugin_register_vcpu_tb_exec_cb(struct qemu_plugin_tb* tb, vcpu_udata_cb cb,
                                          enum qemu_plugin_cb_flags flags, void* userdata);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, udata_cb cb, void* userdata);
void qemu_plugin_outs(const char* string);

#define EXPORT __attribute__((visibility("default")))

EXPORT int qemu_plugin_version = 1;

static uint64_t executed_insns;

static void on_tb_exec(unsigned int vcpu_index, void* userdata) {
  (void)vcpu_index;
  __atomic_fetch_add(&executed_insns, (uint64_t)(uintptr_t)userdata, __ATOMIC_RELAXED);
}

static void on_tb_trans(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  const size_t n = qemu_plugin_tb_n_insns(tb);
  qemu_plugin_register_vcpu_tb_exec_cb(tb, on_tb_exec, QEMU_PLUGIN_CB_NO_REGS, (void*)(uintptr_t)n);
}

static void on_exit(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  char line[64];
  snprintf(line, sizeof line, "insns %" PRIu64 "\n",
           __atomic_load_n(&executed_insns, __ATOMIC_RELAXED));
  qemu_plugin_outs(line);
}

EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc,
                               char** argv) {
  (void)info;
  (void)argc;
  (void)argv;
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb_trans);
  qemu_plugin_register_atexit_cb(id, on_exit, NULL);
  return 0;
}
