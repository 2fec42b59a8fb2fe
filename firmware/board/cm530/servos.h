/* The CM-530's servos: the 18 AX-12A (and the camera's pan servo) on the Dynamixel bus, USART1
 * at 1 Mbps, half duplex through the direction pins PB4 (transmit) and PB5 (receive), driven by
 * the motion-page player (pfnav_motion.h) with the book built into the image. */
#ifndef PFNAV_CM530_SERVOS_H
#define PFNAV_CM530_SERVOS_H

#include <stdint.h>

#include "pfnav_link.h"
#include "pfnav_motion.h"

/* apb2_hz: USART1's clock. Reads every driven servo's position (a servo that does not answer
 * starts from the book's first pose) and holds it. */
void servos_init(uint32_t apb2_hz);
/* 0 when the book has no such motion (the PC is told it was refused). */
int servos_start(uint8_t motion, int16_t angle_cdeg, uint32_t now_ms);
/* Plays the motion up to now and sends the pose; 1 and the result when it has ended. */
int servos_ended(uint32_t now_ms, pfl_status* result);
/* Holds the pose sent last, now. */
void servos_halt(void);
/* The camera's pan as commanded, 1/100 degree, left positive (0 without a pan servo). */
int16_t servos_pan_cdeg(void);
/* Bus transactions unanswered. */
uint32_t servos_errors(void);

#endif
