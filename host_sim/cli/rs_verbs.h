/**
 * @file rs_verbs.h
 * @brief Entry points of the ringsim verbs defined in host_sim/cli (the
 *        others: rs_cycle_cli.h, rs_wear_cli.h, rs_compare.h, rs_play.h,
 *        rs_service.h).  Every entry takes argv[0] = the verb name and
 *        returns an exit code of rs_cli.h (rs_exit_t).
 */
#ifndef RS_VERBS_H
#define RS_VERBS_H

/** `ringsim trace`: synthetic cylinder-pressure trace (CSV) on stdout. */
int rs_trace_main(int argc, char **argv);
/** `ringsim gas`: ring-pack gas network to periodic steady state (DIR/gas.csv, JSON). */
int rs_gas_main(int argc, char **argv);
/** `ringsim film`: one ring face at one instant (JSON). */
int rs_film_main(int argc, char **argv);
/** `ringsim soak`: the ECU program over many engine hours with power cuts (JSON, rs_soak.h). */
int rs_soak_main(int argc, char **argv);

/** `ringsim log`: a synthetic multi-cycle engine log of a named scenario (CSV or candump -L, rs_scenario.h). */
int rs_log_main(int argc, char **argv);

/** `ringsim calgen`: write (--out) or inspect (--info) an estimator calibration image (rs_calimg.h). */
int rs_calgen_main(int argc, char **argv);

#endif /* RS_VERBS_H */
