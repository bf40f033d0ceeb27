/**
 * @file rs_service.h
 * @brief Service tester on SocketCAN (`ringsim service`, `rw_hil service`):
 *        the tool side of the authenticated wear-table operations
 *        (firmware/store/rw_svc.h, docs/NVM.md, docs/PROTOCOL.md "Service").
 *
 *   service --can IFACE [--key-file F] [--sa N] [--ecu N] [--timeout-ms N] VERB
 *     read                          status, counters, the wear table and the log
 *     clear                         CLEAR (needs the key)
 *     write liner|ring INDEX PM     WRITE one entry (liner index = bin * 4 + sector)
 *     rebase liner|ring INDEX PM    REBASE a replaced part
 *     (the three take --save FILE: write the frames of the exchange, cansend
 *      format, challenge request first, for a replay test)
 *     replay FILE [--challenge]     send the saved response frames again (after a
 *                                   fresh challenge for the same operation with --challenge)
 *     guess N                       a burst of N responses with random MACs (after one challenge)
 *
 * Prints `service KEY VALUE...` lines (result, status, counter, liner, ring,
 * table_sum, log).  Exit codes (rs_cli.h): 0 the operation was done (read:
 * answered), 1 refused by the ECU or no answer, 2 usage, 3 I/O (key file,
 * interface, --save file, a frame that cannot be sent).
 */
#ifndef RS_SERVICE_H
#define RS_SERVICE_H

/** The `ringsim service` verb: argv[0] is the verb name, options follow. */
int rs_service_main(int argc, char **argv);

/** The same tool under another name (prog starts every message, e.g. "rw_hil service"). */
int rs_service_cmd(const char *prog, int argc, char **argv);

#endif /* RS_SERVICE_H */
