/* What the robot program (app/robot.c) needs of a board: the PC's link, the robot's clock, the
 * motions, the sensors, a random number. Two boards implement it: qemu (QEMU's
 * stm32vldiscovery; the body is pfnav's simulator on a second UART, board/qemu) and cm530 (the
 * BIOLOID's controller, board/cm530). */
#ifndef PFNAV_BOARD_H
#define PFNAV_BOARD_H

#include <stddef.h>
#include <stdint.h>

#include "pfnav_link.h"

void board_init(void);
/* The robot's time in ms (wraps at 2^32). */
uint32_t board_ms(void);
/* The PC's link: bytes received so far, and bytes to send. */
size_t board_link_read(uint8_t* out, size_t max);
void board_link_write(const uint8_t* bytes, size_t size);
/* Starts a motion (pfl_command's motion and angle); 0 when the body did not take it. */
int board_start_motion(uint8_t motion, int16_t angle_cdeg);
/* 1 when the motion started last has ended, with its result. */
int board_motion_ended(pfl_status* result);
/* Stops the motion now: the PC went quiet (new_session 0) or a new PC took over (1). */
void board_stop(int new_session);
/* 0 when the sensors could not be read. */
int board_read_sensors(pfl_sensor* m);
uint32_t board_random(void);
/* The program's counters (pfnav_dxl.h's body_firmware_stat order), for the board to report. */
void board_report(const uint32_t counters[], unsigned count);
/* Nothing to do until the next interrupt (a received byte, the clock's tick): sleep. */
void board_idle(void);
/* Called by the fault handler: stop everything that moves. */
void board_fault(void);

#endif
