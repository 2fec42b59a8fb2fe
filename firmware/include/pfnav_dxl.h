/* Dynamixel Protocol 1.0 (Robotis; the protocol the CM-530 speaks to its AX-12A servos) and the
 * register map of pfnav's virtual body device on that bus. C99, no malloc, no I/O.
 *
 * Packet: FF FF | id | length (= parameters + 2) | instruction or error | parameters | checksum
 * checksum = ~(id + length + instruction + parameters) & 0xFF. The master sends instruction
 * packets; the addressed device answers with a status packet (its error byte, then data).
 * On the qemu board the body is such a device (docs/body-bus.md): the firmware writes a motion
 * into its registers and reads the motion's state and the sensors back. */
#ifndef PFNAV_DXL_H
#define PFNAV_DXL_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define DXL_MAX_PARAMS 120u
#define DXL_MAX_PACKET (DXL_MAX_PARAMS + 6u)
#define DXL_BROADCAST 0xFEu

#define DXL_PING 0x01u
#define DXL_READ 0x02u       /* params: address, count */
#define DXL_WRITE 0x03u      /* params: address, data... */
#define DXL_SYNC_WRITE 0x83u /* to DXL_BROADCAST, no answer: address, width, (id, data)... */

/* Error bits of a status packet. */
#define DXL_ERR_RANGE 0x08u       /* an address or count outside the device's table */
#define DXL_ERR_CHECKSUM 0x10u    /* (never sent: a bad packet gets no answer) */
#define DXL_ERR_INSTRUCTION 0x40u /* an unknown instruction, or a write to a read-only byte */

typedef struct {
  uint8_t id;
  uint8_t code; /* instruction (master to device) or error (device to master) */
  uint8_t count;
  uint8_t params[DXL_MAX_PARAMS];
} dxl_packet;

/* Writes the packet into out; returns its size, or 0 when count > DXL_MAX_PARAMS or out is too
 * small. */
size_t dxl_encode(const dxl_packet* p, uint8_t* out, size_t capacity);

typedef struct {
  uint32_t packets;         /* complete packets with a right checksum */
  uint32_t checksum_errors; /* a complete packet whose checksum did not match */
  uint32_t dropped_bytes;   /* bytes thrown away while looking for FF FF */
} dxl_decoder_stats;

/* A stream decoder: push bytes, take packets. A bad checksum or an impossible length rejects the
 * packet and the search resumes one byte after its FF FF. */
typedef struct {
  uint8_t buffer[DXL_MAX_PACKET];
  size_t size;
  dxl_decoder_stats stats;
} dxl_decoder;

void dxl_decoder_init(dxl_decoder* d);
/* 1 and a packet when the byte completes one. */
int dxl_decoder_push(dxl_decoder* d, uint8_t byte, dxl_packet* out);

/* A SYNC WRITE of one u16 register (address) to each of count devices; 0 when it does not fit
 * one packet (count > 39). */
int dxl_sync_write16(dxl_packet* p, uint8_t address, const uint8_t* ids, const uint16_t* values,
                     unsigned count);

/* Little-endian register access. */
void dxl_put16(uint8_t* p, uint16_t v);
void dxl_put32(uint8_t* p, uint32_t v);
uint16_t dxl_get16(const uint8_t* p);
uint32_t dxl_get32(const uint8_t* p);

/* The virtual body device (docs/body-bus.md has the table with units). */
#define BODY_ID 100u
#define BODY_MODEL 0x4650u /* "PF" */
#define BODY_VERSION 1u

#define BODY_MODEL_NUMBER 0x00u /* u16 RO */
#define BODY_FIRMWARE 0x02u     /* u8 RO: the device's table version */
#define BODY_SPEED 0x04u        /* u16 RO: simulated seconds per wall second (1 on a robot) */
/* The motion to start: motion, angle, then a write of the control byte starts or stops it. */
#define BODY_MOTION 0x08u  /* u8 RW: 0..PFL_MOTION_COUNT-1 */
#define BODY_ANGLE 0x09u   /* i16 RW: 1/100 degree */
#define BODY_CONTROL 0x0Bu /* u8 W: BODY_GO / BODY_STOP_* / BODY_RESET */
#define BODY_GO 1u
#define BODY_STOP_WATCHDOG 2u /* the PC went quiet: stop where you are */
#define BODY_STOP_SESSION 3u  /* a new PC: stop, and (simulated) back to the world's start */
/* The last motion: RO. */
#define BODY_STATE 0x10u    /* u8: 0 idle, PFL_RUNNING, PFL_DONE */
#define BODY_STARTS 0x11u   /* u8: motions started (wraps): which motion the state is about */
#define BODY_DURATION 0x12u /* u32 ms */
#define BODY_MOVED 0x16u    /* u16 mm */
#define BODY_STEPS 0x18u    /* u8 */
#define BODY_OUTCOME 0x19u  /* u8: PFL_OUT_* */
#define BODY_STATUS_SIZE 10u
/* The sensors now, RO, in pfnav_link.h's sensor frame layout (pfl_sensor, without the region
 * count's padding): time u32 ms, ir_adc 3 x u16, pan i16 cdeg, flags u8, count u8, then six
 * regions of 11 bytes (color, pixels u16, cx16 u16, cy16 u16, min_x, max_x, min_y, max_y). */
#define BODY_SENSORS 0x20u
#define BODY_SENSORS_SIZE 80u
/* What the firmware reports of itself, RW (the firmware writes it; the body side logs it):
 * u32 counters in the order of body_firmware_stat. */
#define BODY_FIRMWARE_STATS 0x70u
typedef enum {
  BODY_FW_FRAMES,         /* good frames from the PC */
  BODY_FW_CRC_ERRORS,     /* frames with a bad CRC, rejected */
  BODY_FW_HEADER_ERRORS,  /* impossible headers, rejected */
  BODY_FW_DROPPED_BYTES,  /* bytes thrown away between frames */
  BODY_FW_COMMANDS,       /* commands executed (each once) */
  BODY_FW_DUPLICATES,     /* retransmissions answered with the status again */
  BODY_FW_STALE,          /* late, out-of-window or malformed commands ignored */
  BODY_FW_WATCHDOG_STOPS, /* the PC went quiet: motion stopped */
  BODY_FW_SESSIONS,       /* sessions opened */
  BODY_FW_FOREIGN,        /* frames of another session, ignored */
  BODY_FW_REFUSED_HELLOS, /* HELLOs while a live PC held the session */
  BODY_FW_BUS_ERRORS,     /* body-bus transactions unanswered or malformed */
  BODY_FW_RX_OVERRUNS,    /* bytes from the PC lost before the program read them */
  BODY_FW_COUNT
} body_firmware_stat;
#define BODY_TABLE_SIZE (BODY_FIRMWARE_STATS + 4u * BODY_FW_COUNT)

#include "pfnav_link.h"
/* The sensor block (BODY_SENSORS) to and from the link library's message: the sensor frame's
 * payload; unpack checks it as the frame's unpacker does (0 when a field is impossible). */
void body_pack_sensors(const pfl_sensor* m, uint8_t out[BODY_SENSORS_SIZE]);
int body_unpack_sensors(const uint8_t in[BODY_SENSORS_SIZE], pfl_sensor* m);

#ifdef __cplusplus
}
#endif

#endif
