/* pfnav link protocol, the robot's side (and the PC's: pfnav links this same code).
 * C99, no malloc, no floating point, no I/O: the caller moves the bytes. docs/protocol.md
 * specifies the frames; firmware/test-vectors.txt holds vectors both sides are tested against.
 *
 * Frame: A5 5A | version | type | session (u32) | seq | ack | length | payload[length]
 *        | [tag: SipHash-2-4, 8 bytes, when the type's top bit says so] | CRC-16 (big endian)
 * The CRC (CCITT-FALSE: poly 0x1021, init 0xFFFF) covers version..tag; the tag (keyed with a
 * pre-shared key) covers version..payload. */
#ifndef PFNAV_LINK_H
#define PFNAV_LINK_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PFL_SYNC0 0xA5u
#define PFL_SYNC1 0x5Au
#define PFL_VERSION 2u
#define PFL_HEADER_SIZE 11u
#define PFL_OVERHEAD 13u /* header and CRC */
#define PFL_TAG_SIZE 8u  /* the SipHash-2-4 tag of an authenticated frame */
#define PFL_KEY_SIZE 16u
#define PFL_AUTHENTICATED 0x80u /* in the type byte: a tag follows the payload */
#define PFL_MAX_PAYLOAD 96u
#define PFL_MAX_FRAME (PFL_OVERHEAD + PFL_MAX_PAYLOAD + PFL_TAG_SIZE)
#define PFL_MAX_REGIONS 6u /* the largest colour regions a sensor frame carries */

typedef enum {
  PFL_SENSOR = 1,    /* robot -> PC: IR, pan, flags, colour regions */
  PFL_COMMAND = 2,   /* PC -> robot: one motion; retransmitted until its status says done */
  PFL_STATUS = 3,    /* robot -> PC: the state and outcome of a command */
  PFL_HEARTBEAT = 4, /* either way: "still here" when there is nothing else to send */
  PFL_HELLO = 5,     /* PC -> robot, session 0: open a session (u32 nonce of the PC's) */
  PFL_WELCOME = 6    /* robot -> PC: the session opened, its id in the header (nonce echoed) */
} pfl_type;

typedef struct {
  uint8_t type, seq, ack, length;
  uint32_t session;      /* 0 in a HELLO; the robot's id of the session in every other frame */
  uint8_t authenticated; /* decoded: the frame carried a tag (in tag); encode: add one */
  uint8_t tag[PFL_TAG_SIZE];
  uint8_t payload[PFL_MAX_PAYLOAD];
} pfl_frame;

uint16_t pfl_crc16(const uint8_t* data, size_t size, uint16_t crc);
#define PFL_CRC_INIT 0xFFFFu

/* SipHash-2-4 (Aumasson & Bernstein) of data under a 16-byte key. */
uint64_t pfl_siphash24(const uint8_t key[PFL_KEY_SIZE], const uint8_t* data, size_t size);

/* Writes the frame into out (at least PFL_OVERHEAD + length bytes, + PFL_TAG_SIZE with a key);
 * returns its size, or 0 when the frame is invalid (unknown type, payload too long) or out is
 * too small. With a key (not NULL) the frame is authenticated: it carries the tag. */
size_t pfl_encode(const pfl_frame* frame, const uint8_t* key, uint8_t* out, size_t capacity);
/* 1 when the frame carries a tag and the tag is right under key. */
int pfl_authentic(const pfl_frame* frame, const uint8_t key[PFL_KEY_SIZE]);

/* Why bytes were thrown away; counters only grow (they wrap at 2^32). */
typedef struct {
  uint32_t frames;        /* complete frames with a good CRC */
  uint32_t crc_errors;    /* a well-formed header whose CRC did not match */
  uint32_t header_errors; /* sync found, but version, type or length impossible */
  uint32_t dropped_bytes; /* bytes discarded while looking for the next frame */
} pfl_decoder_stats;

/* A byte-stream decoder: push bytes as they come, then take frames out while there are any. A
 * corrupted or cut frame is rejected and counted, and the search resumes one byte after its
 * sync, so a good frame that follows (or hides inside it) is still found. */
typedef struct {
  uint8_t buffer[PFL_MAX_FRAME];
  size_t size;
  pfl_decoder_stats stats;
} pfl_decoder;

void pfl_decoder_init(pfl_decoder* d);
/* Returns 0 when the buffer is full: call pfl_decoder_next first (it always makes room). */
int pfl_decoder_push(pfl_decoder* d, uint8_t byte);
/* 1 and a frame when one is complete, else 0. */
int pfl_decoder_next(pfl_decoder* d, pfl_frame* out);

/* Messages: fixed-point fields, little endian on the wire. */
typedef struct {
  uint8_t color;
  uint16_t pixels;
  uint16_t cx16, cy16; /* centroid in 1/16 pixel */
  uint8_t min_x, max_x, min_y, max_y;
} pfl_region;

#define PFL_FLAG_FALLEN 0x01u
#define PFL_FLAG_BATTERY_LOW 0x02u
#define PFL_FLAG_STOPPED 0x04u /* the watchdog stopped the robot: no command or heartbeat */

typedef struct {
  uint32_t time_ms;
  uint16_t ir_adc[3]; /* front, left, right */
  int16_t pan_cdeg;   /* camera pan, 1/100 degree, left positive */
  uint8_t flags;      /* PFL_FLAG_* */
  uint8_t region_count;
  pfl_region regions[PFL_MAX_REGIONS];
} pfl_sensor;

#define PFL_MOTION_COUNT                                                   \
  9u /* walk short/medium/long, turn left/right/around, pan, knock, get up \
      */

typedef struct {
  uint8_t motion;     /* 0..PFL_MOTION_COUNT-1, in the order of pfnav::robot::Motion */
  int16_t angle_cdeg; /* turn angle or pan target, 1/100 degree (|angle| <= 180°) */
} pfl_command;

typedef enum { PFL_RUNNING = 1, PFL_DONE = 2 } pfl_state;

#define PFL_OUT_FELL 0x01u
#define PFL_OUT_BUMPED 0x02u
#define PFL_OUT_SLIPPED 0x04u
#define PFL_OUT_KNOCKED_DOWN 0x08u
#define PFL_OUT_REFUSED 0x10u
#define PFL_OUT_ABORTED 0x20u /* stopped by the watchdog before the end */

typedef struct {
  uint8_t command_seq; /* the seq of the command this is about */
  uint8_t state;       /* pfl_state */
  uint32_t duration_ms;
  uint16_t moved_mm;
  uint8_t steps;
  uint8_t outcome; /* PFL_OUT_* */
} pfl_status;

/* Each pack fills frame->type, length and payload (seq and ack are the caller's). Each unpack
 * checks the type, the exact length and every field's range; 0 means "reject the frame". */
void pfl_pack_sensor(const pfl_sensor* m, pfl_frame* f);
int pfl_unpack_sensor(const pfl_frame* f, pfl_sensor* m);
void pfl_pack_command(const pfl_command* m, pfl_frame* f);
int pfl_unpack_command(const pfl_frame* f, pfl_command* m);
void pfl_pack_status(const pfl_status* m, pfl_frame* f);
int pfl_unpack_status(const pfl_frame* f, pfl_status* m);
void pfl_pack_heartbeat(uint32_t time_ms, pfl_frame* f);
int pfl_unpack_heartbeat(const pfl_frame* f, uint32_t* time_ms);
void pfl_pack_hello(uint32_t nonce, pfl_frame* f); /* also sets session 0 */
int pfl_unpack_hello(const pfl_frame* f, uint32_t* nonce);
void pfl_pack_welcome(uint32_t nonce, pfl_frame* f);
int pfl_unpack_welcome(const pfl_frame* f, uint32_t* nonce);

/* The robot's session (docs/protocol.md, "Sessions"): a PC opens one with a HELLO; the robot
 * chooses its id (from the caller's random number) and answers WELCOME. Only frames of the
 * current session count: they feed the watchdog, and their commands run once each, in order,
 * inside a window of PFL_WINDOW numbers ahead of the last one; everything else is ignored and
 * counted. A HELLO opens a new session only when there is none or the current one's PC has gone
 * quiet (the watchdog stopped the robot): a restarted PC is obeyed within the watchdog's time,
 * a replayed HELLO cannot take a robot from a live PC, and frames captured in an earlier
 * session never match the new id. With a key every frame must carry a right tag. Time is the
 * caller's millisecond tick (wraps at 2^32; only differences are used). */
typedef struct {
  uint32_t session;     /* the current session's id; 0: none yet */
  uint32_t pc_nonce;    /* the nonce of the HELLO that opened it */
  const uint8_t* key;   /* PFL_KEY_SIZE bytes, or NULL: frames are not authenticated */
  uint8_t tx_seq;       /* the seq of the robot's next frame */
  uint8_t last_command; /* the seq of the last command accepted (0: none in this session) */
  uint8_t has_command;
  uint8_t stopped; /* the watchdog fired; cleared by the next frame of the session */
  uint32_t watchdog_ms, last_heard_ms;
  pfl_status status; /* of the last command: RUNNING, then DONE with its outcome */
  uint32_t commands, duplicates, stale, rejected, watchdog_stops;
  uint32_t sessions;        /* sessions opened */
  uint32_t foreign;         /* frames of another session (or before any) */
  uint32_t refused_hellos;  /* HELLOs while a live PC holds the session */
  uint32_t unauthenticated; /* frames without a right tag (with a key) */
} pfl_robot;

/* A command more than this many numbers ahead of the last is out of the window (never a PC's:
 * it numbers commands one by one, and gives up on one at most after 8 s), and so is any older
 * one (a late copy). */
#define PFL_WINDOW 16

typedef enum {
  PFL_ROBOT_NONE = 0,
  PFL_ROBOT_EXECUTE = 1, /* a new command (in *command): start it; send its RUNNING status */
  PFL_ROBOT_REPLY = 2,   /* a retransmission of the current command: send its status again */
  PFL_ROBOT_SESSION = 3, /* a new session: stop any motion, reset, answer with the WELCOME */
  PFL_ROBOT_WELCOME = 4  /* the HELLO of the current session again: send the WELCOME again */
} pfl_robot_action;

/* key: PFL_KEY_SIZE bytes that outlive the session, or NULL. */
void pfl_robot_init(pfl_robot* r, uint32_t watchdog_ms, uint32_t now_ms, const uint8_t* key);
/* A frame from the PC; random: a fresh random number (used for a new session's id). NONE: a
 * heartbeat, a late or foreign copy, or a frame that is not for the robot. */
pfl_robot_action pfl_robot_receive(pfl_robot* r, const pfl_frame* f, uint32_t now_ms,
                                   uint32_t random, pfl_command* command);
/* 1 once when nothing valid has been heard for watchdog_ms: stop moving now. */
int pfl_robot_watchdog(pfl_robot* r, uint32_t now_ms);
/* The current command has ended with this outcome (its status becomes DONE). */
void pfl_robot_finish(pfl_robot* r, uint32_t duration_ms, uint16_t moved_mm, uint8_t steps,
                      uint8_t outcome);
/* The next frame to send: the current command's status, the WELCOME, or a sensor frame. Send
 * them with pfl_encode(f, r->key, ...). */
void pfl_robot_status_frame(pfl_robot* r, pfl_frame* f);
void pfl_robot_welcome_frame(pfl_robot* r, pfl_frame* f);
void pfl_robot_sensor_frame(pfl_robot* r, const pfl_sensor* m, pfl_frame* f);

/* The stock Robotis link (RC-100 / Zigbee SDK): FF 55 DL ~DL DH ~DH, 16 bits per packet. */
#define PFL_RC100_SIZE 6u
void pfl_rc100_encode(uint16_t value, uint8_t out[PFL_RC100_SIZE]);
typedef struct {
  uint8_t buffer[PFL_RC100_SIZE];
  size_t size;
  uint32_t packets, rejected, dropped_bytes;
} pfl_rc100_decoder;
void pfl_rc100_init(pfl_rc100_decoder* d);
/* 1 and the value when a packet with both complements right is complete. */
int pfl_rc100_push(pfl_rc100_decoder* d, uint8_t byte, uint16_t* value);

/* The compatibility encoding inside the 16 bits (docs/protocol.md): a 4-bit channel, a 12-bit
 * value. Channel 1 carries a command: motion << 8 | degrees (turns: 0..180; pan: angle + 90). */
#define PFL_RC100_COMMAND 1u
#define PFL_RC100_IR_FRONT 2u
#define PFL_RC100_IR_LEFT 3u
#define PFL_RC100_IR_RIGHT 4u
#define PFL_RC100_PIXELS 5u
#define PFL_RC100_CENTROID 6u
#define PFL_RC100_STATUS 7u
uint16_t pfl_rc100_word(uint8_t channel, uint16_t value); /* value & 0xFFF */
uint16_t pfl_rc100_command_word(const pfl_command* c);
/* 0 when the word is no valid command. */
int pfl_rc100_parse_command(uint16_t word, pfl_command* c);

#ifdef __cplusplus
}
#endif

#endif
