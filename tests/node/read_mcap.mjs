#!/usr/bin/env node
// Independent MCAP reader built on Foxglove's TypeScript stack, used from pytest.
//
//   node tests/node/read_mcap.mjs FILE.mcap
//
// Reads FILE twice: once with McapIndexedReader over a file handle (byte-range reads,
// summary CRC, chunk CRCs, attachment CRCs) and once with McapStreamReader over the whole
// file (every record, chunk CRCs, attachment CRCs, plus the data-section CRC computed here).
// Both passes must agree on channels, per-channel message counts and message bytes.
// Every message is decoded as ROS 2 CDR with the schema parsed by @foxglove/rosmsg.
//
// Prints one JSON object on stdout. Exit 0 on success, 1 on any validation/decode
// error (message on stderr), 2 on bad usage.
//
// JSON conventions: int64/uint64 (BigInt) become numbers when they are safe integers,
// decimal strings otherwise; typed arrays become plain arrays; NaN/Infinity/-Infinity
// become the strings "NaN"/"Infinity"/"-Infinity"; nanosecond timestamps at the top
// level are always decimal strings.

import { createHash } from "node:crypto";
import { createReadStream } from "node:fs";
import { open } from "node:fs/promises";
import process from "node:process";

import { crc32Final, crc32Init, crc32Update } from "@foxglove/crc";
import { parse as parseMessageDefinition } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import lz4 from "@foxglove/wasm-lz4";
import zstd from "@foxglove/wasm-zstd";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";

class FailError extends Error {}

function fail(message) {
  throw new FailError(message);
}

/** IReadable over a node file handle: random-access byte-range reads. */
class FileHandleReadable {
  #handle;
  #size;
  constructor(handle, size) {
    this.#handle = handle;
    this.#size = size;
  }
  async size() {
    return this.#size;
  }
  async read(offset, size) {
    if (offset < 0n || size < 0n || offset + size > this.#size) {
      fail(`read out of bounds: offset ${offset} size ${size} file size ${this.#size}`);
    }
    const length = Number(size);
    const buffer = new Uint8Array(length);
    let done = 0;
    while (done < length) {
      const { bytesRead } = await this.#handle.read(buffer, done, length - done, Number(offset) + done);
      if (bytesRead === 0) {
        fail(`short read at offset ${Number(offset) + done}`);
      }
      done += bytesRead;
    }
    return buffer;
  }
}

function checkedDecompress(name, fn) {
  return (buffer, decompressedSize) => {
    let out;
    try {
      out = fn(buffer, Number(decompressedSize));
    } catch (err) {
      fail(`${name} chunk decompression failed: ${err instanceof Error ? err.message : String(err)}`);
    }
    if (BigInt(out.byteLength) !== decompressedSize) {
      fail(`${name} chunk decompressed to ${out.byteLength} bytes, expected ${decompressedSize}`);
    }
    return out;
  };
}

/** Convert decoded values into something JSON.stringify handles losslessly-ish. */
function toJson(value) {
  if (typeof value === "bigint") {
    const n = Number(value);
    return Number.isSafeInteger(n) ? n : value.toString();
  }
  if (typeof value === "number") {
    if (Number.isNaN(value)) return "NaN";
    if (value === Infinity) return "Infinity";
    if (value === -Infinity) return "-Infinity";
    return value;
  }
  if (value == null || typeof value !== "object") {
    return value;
  }
  if (ArrayBuffer.isView(value)) {
    return Array.from(value, toJson);
  }
  if (Array.isArray(value)) {
    return value.map(toJson);
  }
  if (value instanceof Map) {
    return Object.fromEntries(Array.from(value, ([k, v]) => [String(k), toJson(v)]));
  }
  return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, toJson(v)]));
}

const MASK64 = (1n << 64n) - 1n;

/** Order-independent digest contribution of one message (channel-local). */
function messageDigest(message) {
  const h = createHash("sha256");
  const head = Buffer.alloc(20);
  head.writeBigUInt64LE(message.logTime, 0);
  head.writeBigUInt64LE(message.publishTime, 8);
  head.writeUInt32LE(message.sequence >>> 0, 16);
  h.update(head);
  h.update(message.data);
  return h.digest().readBigUInt64LE(0);
}

function describeChannel(channel) {
  return `channel ${channel.id} (${channel.topic})`;
}

function buildDecoder(channel, schema) {
  if (channel.messageEncoding !== "cdr") {
    fail(`${describeChannel(channel)}: message encoding ${JSON.stringify(channel.messageEncoding)}, expected "cdr"`);
  }
  if (schema == undefined) {
    fail(`${describeChannel(channel)}: no schema (schema id ${channel.schemaId})`);
  }
  if (schema.encoding !== "ros2msg") {
    fail(`${describeChannel(channel)}: schema encoding ${JSON.stringify(schema.encoding)}, expected "ros2msg"`);
  }
  const text = new TextDecoder("utf-8", { fatal: true }).decode(schema.data);
  let definitions;
  try {
    definitions = parseMessageDefinition(text, { ros2: true });
  } catch (err) {
    fail(`${describeChannel(channel)}: cannot parse schema ${schema.name}: ${err.message}`);
  }
  let reader;
  try {
    reader = new MessageReader(definitions);
  } catch (err) {
    fail(`${describeChannel(channel)}: cannot build MessageReader for ${schema.name}: ${err.message}`);
  }
  return {
    schemaName: schema.name,
    decode(message) {
      let decoded;
      try {
        decoded = reader.readMessage(message.data);
      } catch (err) {
        fail(
          `${describeChannel(channel)}: cannot decode ${schema.name} message at log time ${message.logTime}: ${err.message}`,
        );
      }
      // CDR ignores trailing bytes; allow only up to 3 bytes of alignment padding.
      const trailing = message.data.byteLength - reader.lastReadByteLength();
      if (trailing > 3) {
        fail(
          `${describeChannel(channel)}: ${trailing} trailing bytes after ${schema.name} message at log time ${message.logTime} (schema/payload mismatch?)`,
        );
      }
      return decoded;
    },
  };
}

async function indexedPass(handle, size, decompressHandlers) {
  const reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle, size),
    decompressHandlers,
  });

  const decoders = new Map();
  for (const channel of reader.channelsById.values()) {
    decoders.set(channel.id, buildDecoder(channel, reader.schemasById.get(channel.schemaId)));
  }

  const perChannel = new Map(); // channel id -> {count, digest}
  const topics = {};
  let total = 0;
  let firstLog;
  let lastLog;
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(message.channelId);
    const decoder = decoders.get(message.channelId);
    if (channel == undefined || decoder == undefined) {
      fail(`message on unknown channel id ${message.channelId}`);
    }
    const decoded = decoder.decode(message);
    total += 1;
    if (firstLog == undefined || message.logTime < firstLog) firstLog = message.logTime;
    if (lastLog == undefined || message.logTime > lastLog) lastLog = message.logTime;

    const pc = perChannel.get(channel.id) ?? { count: 0, digest: 0n };
    pc.count += 1;
    pc.digest = (pc.digest + messageDigest(message)) & MASK64;
    perChannel.set(channel.id, pc);

    let entry = topics[channel.topic];
    if (entry == undefined) {
      entry = topics[channel.topic] = { schema: decoder.schemaName, count: 0, first: undefined, last: undefined };
      entry._firstTime = message.logTime;
      entry._lastTime = message.logTime;
      entry.first = decoded;
      entry.last = decoded;
    } else if (entry.schema !== decoder.schemaName) {
      fail(`topic ${channel.topic} has channels with different schemas (${entry.schema}, ${decoder.schemaName})`);
    }
    entry.count += 1;
    if (message.logTime < entry._firstTime) {
      entry._firstTime = message.logTime;
      entry.first = decoded;
    }
    if (message.logTime >= entry._lastTime) {
      entry._lastTime = message.logTime;
      entry.last = decoded;
    }
  }
  // Channels without messages still appear in the output.
  for (const channel of reader.channelsById.values()) {
    if (topics[channel.topic] == undefined) {
      topics[channel.topic] = { schema: decoders.get(channel.id).schemaName, count: 0, first: null, last: null };
    }
  }

  const metadata = {};
  let metadataCount = 0;
  for await (const record of reader.readMetadata()) {
    metadataCount += 1;
    metadata[record.name] = { ...(metadata[record.name] ?? {}), ...Object.fromEntries(record.metadata) };
  }
  const attachments = [];
  for await (const record of reader.readAttachments({ validateCrcs: true })) {
    attachments.push(record.name);
  }

  const stats = reader.statistics;
  if (stats != undefined) {
    if (stats.messageCount !== BigInt(total)) {
      fail(`statistics messageCount ${stats.messageCount} but indexed reader found ${total} messages`);
    }
    for (const [id, count] of stats.channelMessageCounts) {
      const found = perChannel.get(id)?.count ?? 0;
      if (count !== BigInt(found)) {
        fail(`statistics count for channel ${id} is ${count} but indexed reader found ${found}`);
      }
    }
    if (stats.attachmentCount !== attachments.length) {
      fail(`statistics attachmentCount ${stats.attachmentCount} but found ${attachments.length} attachments`);
    }
    if (stats.metadataCount !== metadataCount) {
      fail(`statistics metadataCount ${stats.metadataCount} but found ${metadataCount} metadata records`);
    }
    if (total > 0 && (stats.messageStartTime !== firstLog || stats.messageEndTime !== lastLog)) {
      fail(
        `statistics time range [${stats.messageStartTime}, ${stats.messageEndTime}] != messages [${firstLog}, ${lastLog}]`,
      );
    }
  }

  return { reader, decoders, perChannel, topics, metadata, metadataCount, attachments, total, firstLog, lastLog };
}

async function streamPass(path, decoders, dataEndOffset, decompressHandlers) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  const perChannel = new Map();
  const channels = new Map();
  let header;
  let footer;
  let dataEnd;
  let attachmentCount = 0;
  let metadataCount = 0;
  let recordIndex = 0;

  let crc = crc32Init();
  let position = 0;

  const handle = (record) => {
    recordIndex += 1;
    if (recordIndex === 1 && record.type !== "Header") {
      fail(`stream: first record is ${record.type}, expected Header`);
    }
    switch (record.type) {
      case "Header":
        header = record;
        break;
      case "Channel":
        channels.set(record.id, record);
        break;
      case "Message": {
        const decoder = decoders.get(record.channelId);
        if (decoder == undefined) {
          fail(`stream: message on channel id ${record.channelId} which is not in the summary`);
        }
        decoder.decode(record);
        const pc = perChannel.get(record.channelId) ?? { count: 0, digest: 0n };
        pc.count += 1;
        pc.digest = (pc.digest + messageDigest(record)) & MASK64;
        perChannel.set(record.channelId, pc);
        break;
      }
      case "Attachment":
        attachmentCount += 1;
        break;
      case "Metadata":
        metadataCount += 1;
        break;
      case "DataEnd":
        dataEnd = record;
        break;
      case "Footer":
        footer = record;
        break;
      default:
        break;
    }
  };

  const stream = createReadStream(path, { highWaterMark: 1 << 20 });
  for await (const data of stream) {
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    if (position < dataEndOffset) {
      const take = Math.min(bytes.byteLength, dataEndOffset - position);
      crc = crc32Update(crc, bytes.subarray(0, take));
    }
    position += bytes.byteLength;
    reader.append(bytes);
    for (let record; (record = reader.nextRecord()); ) {
      handle(record);
    }
  }
  if (footer == undefined || !reader.done()) {
    fail("stream: file ended before the Footer record and trailing magic");
  }
  if (dataEnd == undefined) {
    fail("stream: no DataEnd record");
  }
  const dataCrc = crc32Final(crc);
  if (dataEnd.dataSectionCrc !== 0 && dataEnd.dataSectionCrc !== dataCrc) {
    fail(`stream: incorrect data section CRC ${dataCrc} (expected ${dataEnd.dataSectionCrc})`);
  }
  return { header, footer, dataEnd, channels, perChannel, attachmentCount, metadataCount };
}

async function main(argv) {
  if (argv.length !== 1 || argv[0].startsWith("-")) {
    process.stderr.write("usage: node read_mcap.mjs FILE.mcap\n");
    return 2;
  }
  const path = argv[0];

  await zstd.isLoaded;
  await lz4.isLoaded;
  const decompressHandlers = {
    zstd: checkedDecompress("zstd", (buf, size) => zstd.decompress(buf, size)),
    lz4: checkedDecompress("lz4", (buf, size) => lz4(buf, size)),
  };

  const handle = await open(path, "r");
  let indexed;
  try {
    const { size } = await handle.stat();
    indexed = await indexedPass(handle, BigInt(size), decompressHandlers);
  } finally {
    await handle.close();
  }
  const { reader } = indexed;

  if (reader.header.profile !== "ros2") {
    fail(`profile is ${JSON.stringify(reader.header.profile)}, expected "ros2"`);
  }

  const streamed = await streamPass(path, indexed.decoders, Number(reader.dataEndOffset), decompressHandlers);

  if (streamed.header.profile !== reader.header.profile || streamed.header.library !== reader.header.library) {
    fail("stream and indexed readers disagree on the Header record");
  }
  for (const [id, channel] of reader.channelsById) {
    const s = streamed.channels.get(id);
    if (s == undefined || s.topic !== channel.topic || s.schemaId !== channel.schemaId) {
      fail(`${describeChannel(channel)} from the summary is missing or different in the data section`);
    }
  }
  for (const id of new Set([...indexed.perChannel.keys(), ...streamed.perChannel.keys()])) {
    const a = indexed.perChannel.get(id) ?? { count: 0, digest: 0n };
    const b = streamed.perChannel.get(id) ?? { count: 0, digest: 0n };
    if (a.count !== b.count) {
      fail(`channel ${id}: indexed reader found ${a.count} messages, stream reader ${b.count} (unindexed messages?)`);
    }
    if (a.digest !== b.digest) {
      fail(`channel ${id}: message bytes differ between indexed and stream reads`);
    }
  }
  if (streamed.attachmentCount !== indexed.attachments.length) {
    fail(`stream found ${streamed.attachmentCount} attachments, index lists ${indexed.attachments.length}`);
  }
  if (streamed.metadataCount !== indexed.metadataCount) {
    fail(`stream found ${streamed.metadataCount} metadata records, index lists ${indexed.metadataCount}`);
  }

  const channels = {};
  for (const topic of Object.keys(indexed.topics).sort()) {
    const e = indexed.topics[topic];
    channels[topic] = { schema: e.schema, count: e.count, first: toJson(e.first ?? null), last: toJson(e.last ?? null) };
  }
  const out = {
    profile: reader.header.profile,
    library: reader.header.library,
    channels,
    metadata: indexed.metadata,
    attachments: indexed.attachments,
    message_count: indexed.total,
    log_time_first_ns: indexed.firstLog == undefined ? null : indexed.firstLog.toString(),
    log_time_last_ns: indexed.lastLog == undefined ? null : indexed.lastLog.toString(),
  };
  process.stdout.write(`${JSON.stringify(out)}\n`);
  return 0;
}

main(process.argv.slice(2)).then(
  (code) => {
    process.exitCode = code;
  },
  (err) => {
    const msg = err instanceof Error ? err.message : String(err);
    process.stderr.write(`read_mcap: error: ${msg}\n`);
    process.exitCode = 1;
  },
);
