#!/usr/bin/env node
// check_wire.mjs PATH/TO/mavlink_wire_frames: aloft's MAVLink 2 against node-mavlink, an
// independent implementation (its own definitions, from the mavlink-mappings package), both ways.
//   aloft -> node: every frame mavlink_wire_frames writes is split and decoded by node-mavlink,
//     which must find it valid (its CRC with its own CRC_EXTRA), with aloft's header and every
//     field's value; signed frames must verify with node-mavlink's signature check (and fail with
//     another key); node-mavlink re-encoding what it decoded must give the same bytes.
//   node -> aloft: frames node-mavlink encodes (unsigned, signed, all-zero, MAVLink 1, wrongly
//     signed, replayed, corrupted) go to mavlink_wire_frames read, whose FrameParser must take
//     the good ones with node-mavlink's values and refuse the others for the right reason.
// Exit 0 when all holds, 1 naming each difference, 77 (skipped) when node_modules is missing.
import { existsSync, readFileSync } from 'node:fs'
import { spawnSync } from 'node:child_process'
import { dirname, join } from 'node:path'
import { fileURLToPath } from 'node:url'

const here = dirname(fileURLToPath(import.meta.url))
const SKIPPED = 77

if (!existsSync(join(here, 'node_modules', 'node-mavlink', 'package.json'))) {
  console.log(`SKIP: node-mavlink is not installed in ${join(here, 'node_modules')}; ` +
    'install it with tools/aloft setup (npm ci --prefix tests/mavlink_wire)')
  process.exit(SKIPPED)
}
const program = process.argv[2]
if (!program) {
  console.error('usage: check_wire.mjs PATH/TO/mavlink_wire_frames')
  process.exit(2)
}

const {
  MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV1, MavLinkProtocolV2,
  MavLinkPacketSignature, MSG_ID_MAGIC_NUMBER, x25crc, minimal, common,
} = await import('node-mavlink')

const version = name =>
  JSON.parse(readFileSync(join(here, 'node_modules', name, 'package.json'), 'utf8')).version
console.log(`node ${process.version}, node-mavlink ${version('node-mavlink')}, ` +
  `mavlink-mappings ${version('mavlink-mappings')}`)

const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY }
const IDS = [0, 30, 32, 76, 77, 84, 85, 242, 245, 253]
const KEY = Buffer.from(Array.from({ length: 32 }, (_, i) => (0xA5 + 7 * i) & 0xFF))
const OTHER_KEY = Buffer.from(Array.from({ length: 32 }, (_, i) => (0x11 * i + 3) & 0xFF))
const LINK_ID = 5
const ALOFT_TIMESTAMP = 26_999_999_990_000 // signature units: 10 us since 2015-01-01
const NODE_START_MS = MavLinkProtocolV2.SIGNATURE_START_TIME + 270_000_000_000
const NODE_NOW = 270_000_000_000 * 100 // the receiver's time for node's frames

const problems = []
const problem = (where, what) => problems.push(`${where}: ${what}`)
const json = value => JSON.stringify(value, (_, v) => (typeof v === 'bigint' ? `${v}n` : v))

function run(args, input) {
  const result = spawnSync(program, args, { input, encoding: 'utf8', maxBuffer: 1 << 26 })
  if (result.error) throw result.error
  if (result.status !== 0) {
    console.error(result.stderr)
    throw new Error(`${program} ${args.join(' ')} exited ${result.status}`)
  }
  return result.stdout.split('\n').filter(line => line.length > 0).map(line => JSON.parse(line))
}

// node-mavlink's stream pipeline, run over one buffer: the packets and what the splitter counted.
async function split(buffer) {
  const splitter = new MavLinkPacketSplitter()
  const parser = splitter.pipe(new MavLinkPacketParser())
  const packets = []
  parser.on('data', packet => packets.push(packet))
  const done = new Promise((resolve, reject) => {
    parser.on('end', resolve)
    parser.on('error', reject)
    splitter.on('error', reject)
  })
  splitter.end(buffer)
  await done
  return {
    packets,
    valid: splitter.validPackages,
    invalid: splitter.invalidPackages,
    unknown: splitter.unknownPackagesCount,
  }
}

function same(type, expected, actual) {
  if (type === 'uint64_t' || type === 'int64_t') return BigInt(expected) === BigInt(actual)
  if (type.endsWith('[]') && type !== 'char[]') {
    return Array.isArray(actual) && Array.isArray(expected) &&
      expected.length === actual.length && expected.every((value, i) => value === actual[i])
  }
  return expected === actual
}

function compareFields(where, clazz, expected, actual, nameOf) {
  const names = new Set(clazz.FIELDS.map(field => field.source))
  for (const name of Object.keys(expected)) {
    if (!names.has(name)) problem(where, `field ${name} is not in node-mavlink's ${clazz.MSG_NAME}`)
  }
  for (const field of clazz.FIELDS) {
    if (!(field.source in expected)) {
      problem(where, `field ${field.source} missing`)
      continue
    }
    const value = actual[nameOf(field)]
    if (!same(field.type, expected[field.source], value)) {
      problem(where, `${field.source} (${field.type}): expected ${json(expected[field.source])}, ` +
        `got ${json(value)}`)
    }
  }
}

// A signature as node-mavlink makes one, at a raw timestamp (its sign() takes milliseconds).
function signWithNode(unsignedFrame, linkId, key, timestamp) {
  const frame = Buffer.concat([unsignedFrame, Buffer.alloc(MavLinkPacketSignature.SIGNATURE_LENGTH)])
  const signature = new MavLinkPacketSignature(frame)
  signature.linkId = linkId
  signature.timestamp = timestamp
  signature.signature = signature.calculate(key)
  return frame
}

// ---- aloft -> node ----------------------------------------------------------------------------
async function checkAloftFrames() {
  const lines = run(['write', '--key', KEY.toString('hex'), '--link-id', String(LINK_ID),
    '--timestamp', String(ALOFT_TIMESTAMP)])
  const seen = new Set()
  for (const line of lines) {
    const where = `aloft ${line.name} (${line.variant})`
    const clazz = REGISTRY[line.id]
    if (!clazz) { problem(where, `node-mavlink has no message ${line.id}`); continue }
    seen.add(`${line.id}:${line.variant}`)
    if (clazz.MSG_NAME !== line.name) problem(where, `node-mavlink names it ${clazz.MSG_NAME}`)
    if (MSG_ID_MAGIC_NUMBER[line.id] !== line.crc_extra || clazz.MAGIC_NUMBER !== line.crc_extra) {
      problem(where, `CRC_EXTRA ${line.crc_extra}, node-mavlink's ${MSG_ID_MAGIC_NUMBER[line.id]}`)
    }
    if (clazz.PAYLOAD_LENGTH !== line.size_bytes) {
      problem(where, `size ${line.size_bytes}, node-mavlink's ${clazz.PAYLOAD_LENGTH}`)
    }
    const baseSize = clazz.FIELDS.filter(field => !field.extension)
      .reduce((sum, field) => sum + field.size * (field.length || 1), 0)
    if (baseSize !== line.base_size_bytes) {
      problem(where, `base size ${line.base_size_bytes}, node-mavlink's ${baseSize}`)
    }

    const bytes = Buffer.from(line.hex, 'hex')
    const { packets, valid, invalid, unknown } = await split(bytes)
    if (packets.length !== 1 || valid !== 1 || invalid !== 0 || unknown !== 0) {
      problem(where, `node-mavlink found ${packets.length} packets (${valid} valid, ${invalid} ` +
        `with a bad CRC, ${unknown} unknown)`)
      continue
    }
    const packet = packets[0]
    const header = packet.header
    const signed = line.variant === 'signed'
    const expectedHeader = {
      magic: 0xFD, msgid: line.id, sysid: line.system_id, compid: line.component_id,
      seq: line.sequence, payloadLength: line.payload_length,
      incompatibilityFlags: signed ? 1 : 0, compatibilityFlags: 0,
    }
    for (const [key, value] of Object.entries(expectedHeader)) {
      if (header[key] !== value) problem(where, `header ${key}: expected ${value}, got ${header[key]}`)
    }
    const trim = signed ? MavLinkPacketSignature.SIGNATURE_LENGTH + 2 : 2
    if (x25crc(bytes, 1, trim, MSG_ID_MAGIC_NUMBER[line.id]) !== packet.crc) {
      problem(where, 'the checksum is not the X.25 CRC node-mavlink computes')
    }

    const data = packet.protocol.data(packet.payload, clazz)
    compareFields(where, clazz, line.fields, data, field => field.name)

    if (signed) {
      const signature = packet.signature
      if (!signature) { problem(where, 'node-mavlink sees no signature'); continue }
      if (signature.linkId !== line.link_id) problem(where, `link id ${signature.linkId}`)
      if (signature.timestamp !== line.timestamp) {
        problem(where, `timestamp ${signature.timestamp}, expected ${line.timestamp}`)
      }
      if (!signature.matches(KEY)) problem(where, 'the signature does not verify with the key')
      if (signature.matches(OTHER_KEY)) problem(where, 'the signature verifies with another key')
    } else if (packet.signature) {
      problem(where, 'node-mavlink sees a signature on an unsigned frame')
    }

    // node-mavlink re-encoding the decoded message gives aloft's bytes, but for one documented
    // difference: an all-zero payload, which MAVLink 2 keeps one byte of and node-mavlink cuts
    // to nothing.
    const protocol = new MavLinkProtocolV2(header.sysid, header.compid, signed ? 1 : 0)
    let again = protocol.serialize(data, header.seq)
    if (signed) again = signWithNode(again, line.link_id, KEY, line.timestamp)
    const allZero = line.payload_length === 1 && bytes[10] === 0
    if (allZero) {
      if (again[1] !== 0) problem(where, 'node-mavlink kept a byte of an all-zero payload')
    } else if (!again.equals(bytes)) {
      problem(where, `node-mavlink encodes it as ${again.toString('hex')}, aloft as ${line.hex}`)
    }
  }
  for (const id of IDS) {
    for (const variant of ['unsigned', 'signed', 'defaults']) {
      if (!seen.has(`${id}:${variant}`)) problem('aloft -> node', `no ${variant} frame of ${id}`)
    }
  }
  return lines.length
}

// ---- node -> aloft ----------------------------------------------------------------------------
// Distinctive values from node's side, chosen by field type and place (independent of aloft's).
function nodeValue(field, index) {
  const sign = index % 2 ? -1 : 1
  switch (field.type) {
    case 'uint8_t': case 'uint8_t_mavlink_version': return ((31 * index + 7) % 250) + 1
    case 'int8_t': return -(index + 1)
    case 'uint16_t': return 1000 + 4099 * index
    case 'int16_t': return -(1000 + index)
    case 'uint32_t': return 3_000_000_000 + 7919 * index
    case 'int32_t': return sign * (123_456_789 + 1000 * index)
    case 'uint64_t': return 0xFEDCBA987654321n + BigInt(index)
    case 'int64_t': return -(1n << 40n) - BigInt(index)
    case 'float': return Math.fround(sign * (index + 1) * 1.37)
    case 'double': return sign * (index + 1) * 1.37
    case 'float[]':
      return Array.from({ length: field.length }, (_, i) => Math.fround((i + 1) * -0.3 + index))
    case 'char[]': return `node-mavlink field ${index}`.slice(0, field.length)
    default: throw new Error(`no test value for type ${field.type}`)
  }
}

function zeroValue(field) {
  if (field.type === 'uint64_t' || field.type === 'int64_t') return 0n
  if (field.type === 'char[]') return ''
  if (field.type.endsWith('[]')) return new Array(field.length).fill(0)
  return 0
}

function nodeMessage(id, valueOf) {
  const clazz = REGISTRY[id]
  const message = new clazz()
  const expected = {}
  clazz.FIELDS.forEach((field, index) => {
    const value = valueOf(field, index)
    message[field.name] = value
    expected[field.source] = value
  })
  return { message, expected, clazz }
}

async function checkNodeFrames() {
  const cases = []
  let seq = 0
  let ms = NODE_START_MS
  const timestampOf = at => (at - MavLinkProtocolV2.SIGNATURE_START_TIME) * 100
  const unsigned = (message, sysid = 1, compid = 1) =>
    new MavLinkProtocolV2(sysid, compid).serialize(message, seq++ & 0xFF)
  const signedWith = (message, key, sysid = 1, compid = 1) => {
    const protocol = new MavLinkProtocolV2(sysid, compid, MavLinkProtocolV2.IFLAG_SIGNED)
    return protocol.sign(protocol.serialize(message, seq++ & 0xFF), LINK_ID, key, ms++)
  }
  const expectFrame = (name, bytes, keyed, id, expected, verified) =>
    cases.push({ name, hex: bytes.toString('hex'), keyed, id, expected, verified, count: {} })
  const expectRefusal = (name, bytes, keyed, count) =>
    cases.push({ name, hex: bytes.toString('hex'), keyed, count })

  for (const id of IDS) {
    const { message, expected, clazz } = nodeMessage(id, nodeValue)
    expectFrame(`${clazz.MSG_NAME} unsigned`, unsigned(message), false, id, expected, false)
    const signedFrame = signedWith(message, KEY)
    if (!new MavLinkPacketSignature(signedFrame).matches(KEY)) {
      problem('node', `node-mavlink's own signature of ${clazz.MSG_NAME} does not verify`)
    }
    expectFrame(`${clazz.MSG_NAME} signed`, signedFrame, true, id, expected, true)
    const zero = nodeMessage(id, zeroValue)
    expectFrame(`${clazz.MSG_NAME} all zero`, unsigned(zero.message), false, id, zero.expected,
      false)
  }
  const heartbeat = nodeMessage(0, nodeValue).message
  expectRefusal('HEARTBEAT as MAVLink 1', new MavLinkProtocolV1(1, 1).serialize(heartbeat, 3),
    false, { mavlink1: 1, garbage_bytes: 0 })
  expectRefusal('HEARTBEAT signed with another key', signedWith(heartbeat, OTHER_KEY), true,
    { bad_signature: 1 })
  expectRefusal('HEARTBEAT unsigned to a keyed parser', unsigned(heartbeat), true,
    { unsigned_refused: 1 })
  const once = signedWith(heartbeat, KEY, 1, 2)
  expectRefusal('HEARTBEAT signed, then replayed', Buffer.concat([once, once]), true,
    { frames_taken: 1, replayed: 1 })
  const corrupted = Buffer.from(unsigned(heartbeat))
  corrupted[12] ^= 0x01
  expectRefusal('HEARTBEAT corrupted', corrupted, false, { bad_checksum: 1, frames_taken: 0 })

  const input = cases.map(c => JSON.stringify({ hex: c.hex, keyed: c.keyed })).join('\n') + '\n'
  const results = run(['read', '--key', KEY.toString('hex'), '--now', String(NODE_NOW)], input)
  if (results.length !== cases.length) {
    problem('node -> aloft', `${cases.length} lines sent, ${results.length} answered`)
  }
  cases.forEach((c, i) => {
    const where = `node ${c.name}`
    const result = results[i]
    if (!result) return
    for (const [name, value] of Object.entries(c.count)) {
      if (result.counts[name] !== value) {
        problem(where, `${name}: expected ${value}, aloft counted ${result.counts[name]} ` +
          `(${result.last_refusal})`)
      }
    }
    if (c.id === undefined) return
    if (result.frames.length !== 1) {
      problem(where, `aloft took ${result.frames.length} frames (counts ${json(result.counts)}, ` +
        `${result.last_refusal})`)
      return
    }
    const frame = result.frames[0]
    const bytes = Buffer.from(c.hex, 'hex')
    if (frame.id !== c.id) problem(where, `aloft read msgid ${frame.id}`)
    if (frame.sequence !== bytes[4]) problem(where, `aloft read sequence ${frame.sequence}`)
    if (frame.system_id !== 1 || frame.component_id !== 1) problem(where, 'wrong system/component')
    if (frame.signature_verified !== c.verified) {
      problem(where, `signature_verified ${frame.signature_verified}`)
    }
    compareFields(where, REGISTRY[c.id], c.expected, frame.fields, field => field.source)
  })
  return cases.length
}

try {
  const fromAloft = await checkAloftFrames()
  const fromNode = await checkNodeFrames()
  if (problems.length > 0) {
    for (const line of problems) console.log(`FAIL ${line}`)
    console.log(`${problems.length} differences between aloft and node-mavlink`)
    process.exit(1)
  }
  console.log(`ok: ${fromAloft} frames aloft -> node-mavlink, ${fromNode} node-mavlink -> aloft`)
} catch (error) {
  console.log(`FAIL ${error.stack || error}`)
  process.exit(1)
}
