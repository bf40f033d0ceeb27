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
 * table_sum, log).  Exit status: 0 the operation was done (read: answered),
 * 1 refused by the ECU, 2 usage, 3 interface / timeout / key file error.
 */
#ifndef RS_SERVICE_H
#define RS_SERVICE_H

#include <stddef.h>
#include <stdint.h>

int rs_service_main(int argc, char **argv);

/** Read a key file: hex digits (whitespace ignored), 16..64 bytes.  0 ok, -1 error (message on stderr). */
int rs_service_read_key(const char *path, uint8_t *key, size_t cap, size_t *len);

#endif /* RS_SERVICE_H */
