/* The gas box's one entry point: runs a whole coupled session with the controller whose settings
 * are in RUN_FOLDER/kiln-bridge.settings. Returns 0, or the bridge's exit status (64 + code). */
#ifndef KILN_GAS_BOX_H
#define KILN_GAS_BOX_H
#ifdef __cplusplus
extern "C" {
#endif
int kiln_gas_box_run(const char* run_folder);
#ifdef __cplusplus
}
#endif
#endif
