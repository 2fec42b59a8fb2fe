/* The CM-530's IR ports: three of its six OLLO ports, each powered through its SIG_MOT pins and
 * read by ADC1 through the 74HC4052 analog multiplexer (select PC1, PC2): ports 1-3 on SIG_ADC0
 * (PC0, channel 10), ports 4-6 on SIG_ADC1 (PA5, channel 5) — the port map of Robotis's
 * embedded C page for the CM-530. Which port holds which sensor is the build's choice
 * (CM530_IR_FRONT, _LEFT, _RIGHT; 1, 2 and 5 by default, leaving 3 and 4 to the gyro). */
#ifndef PFNAV_CM530_IR_PORTS_H
#define PFNAV_CM530_IR_PORTS_H

#include <stdint.h>

void ir_ports_init(void);
/* The front, left and right sensors' readings on the link's 10-bit scale (0..1023). */
void ir_ports_read(uint16_t out[3]);

#endif
