// This is a generated file! Please edit source .ksy file and use kaitai-struct-compiler to rebuild

(function (root, factory) {
  if (typeof define === 'function' && define.amd) {
    define(['exports', 'kaitai-struct/KaitaiStream'], factory);
  } else if (typeof exports === 'object' && exports !== null && typeof exports.nodeType !== 'number') {
    factory(exports, require('kaitai-struct/KaitaiStream'));
  } else {
    factory(root.Motn || (root.Motn = {}), root.KaitaiStream);
  }
})(typeof self !== 'undefined' ? self : this, function (Motn_, KaitaiStream) {
/**
 * MOTN is the skeletal animation container of Shenmue. The game keeps all of
 * its character motions in one file, `motion.bin` (1,826,800 bytes in the
 * retail game), and the same layout appears as MOTN chunks in its archives.
 * 
 * A file has five regions, in this order:
 * 
 * 1. a 32-byte `header` holding the absolute offsets of the regions, the
 *    entry count (in the low 12 bits of `attributes`, plus one; no
 *    terminating entry is stored) and the file length;
 * 2. the sequence table (`entries`): per entry an offset of its record
 *    relative to the data section and an absolute offset of its extra-data
 *    block;
 * 3. the extra-data blocks (a 12-byte header, fixed-size commands, then
 *    events such as footsteps; not needed to decode keyframes), back to
 *    back up to the name table;
 * 4. the name table: one u4 absolute pointer per entry, then the
 *    NUL-terminated ASCII names back to back;
 * 5. the data section: the records, tiled with no gaps and only 2-byte
 *    aligned, followed by a 32-byte build stamp (`data_section.trailer`).
 * 
 * Both tiled regions can be walked without the table: `extra_data` and
 * `data_section` parse each structure where the previous one ends, which
 * also finds the records no entry references (7 "orphans" in the retail
 * file). Together with the header, the tables, the names and the two
 * paddings (`file_header.reserved`, `name_strings.padding`), every byte of
 * the retail file belongs to a field of this spec.
 * 
 * Several entries may share one record (mirrored `_L`/`_R` names and
 * aliases): the retail file has 1,559 entries and 1,319 distinct records.
 * 
 * A record starts with the frame count and a rig word. When bit 15 of the
 * rig word is clear the record is **keyframed**, the common kind (1,293 of
 * the retail file's referenced records), made of five blocks:
 * 
 * - block 1, at 0x0C: one u2 per animated bone, `bone_id << 9` plus six
 *   channel bits (pos x/y/z = 0x100/0x80/0x40, rot x/y/z = 0x20/0x10/0x08),
 *   ended by a 0 word. Every set bit is one *track*; tracks are numbered
 *   in this order (bone by bone, then px, py, pz, rx, ry, rz).
 * - block 2: per track the number of intermediate keys (u1, or u2 when bit
 *   15 of the frame word is set). Each track also has an implicit first key
 *   at frame 0 and an implicit last key at frame `num_frames - 1`.
 * - block 3: per track the frame numbers of its intermediate keys (u1, or
 *   u2 after a 2-byte alignment when `num_frames > 255`).
 * - block 4: per track, two bits per key packed most significant first,
 *   `ceil(num_keys / 4)` bytes, then one zero byte if needed to align
 *   block 5 to 2 bytes.
 * - block 5: per track, per key, as many u2 words as the key's 2-bit code:
 *   0 = no data, 1 = [value], 2 = [slope, value], 3 = [slope_in,
 *   slope_out, value]. The words are IEEE binary16 floats: positions in
 *   metres, rotations in revolutions (1.0 = 360 degrees), slopes in units
 *   per second at 30 frames per second.
 * 
 * The other two record kinds (bit 15 of the rig word set) are per-frame
 * sampled skeletons (0x8000 | rig) and prop/object animations (0xffff).
 * 
 * Every figure in these docs was checked against the retail file; the
 * project's docs/FORMAT.md lists the command behind each one.
 * @see {@link https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md|DashGL Tool-ShenmueMotn, README (the block layout)}
 * @see {@link https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp|ShenmueDK, motn.cpp (reader)}
 * @see {@link https://github.com/Shenmue-Mods/ShenmueDKPy/blob/ad8943a5eb613d7632e314443afa5022d0e2d213/files/animation/motn.py|ShenmueDKPy, motn.py (reader)}
 * @see {@link https://github.com/Shenmue-Mods/Knowledgebase/blob/ad31eeb8c09aee4c7187679ea6706c909ba8f2e8/Whats_Shenmue/MOTION_BIN_File_Structure.md|Shenmue-Mods Knowledgebase, MOTION.BIN file structure}
 * @see {@link https://www.shenmuedojo.com/forum/index.php?threads/shenmue-animation-debug-thread.3054/|Source}
 */

var Motn = (function() {
  Motn.Axis = Object.freeze({
    X: 0,
    Y: 1,
    Z: 2,

    0: "X",
    1: "Y",
    2: "Z",
  });

  Motn.ChannelKind = Object.freeze({
    POS: 0,
    ROT: 1,

    0: "POS",
    1: "ROT",
  });

  Motn.KeyCode = Object.freeze({
    NONE: 0,
    VALUE: 1,
    SLOPE_VALUE: 2,
    SLOPES_VALUE: 3,

    0: "NONE",
    1: "VALUE",
    2: "SLOPE_VALUE",
    3: "SLOPES_VALUE",
  });

  Motn.RecordKind = Object.freeze({
    KEYFRAMED: 0,
    SAMPLED: 1,
    PROP: 2,

    0: "KEYFRAMED",
    1: "SAMPLED",
    2: "PROP",
  });

  function Motn(_io, _parent, _root) {
    this._io = _io;
    this._parent = _parent;
    this._root = _root || this;

    this._read();
  }
  Motn.prototype._read = function() {
    this.header = new FileHeader(this._io, this, this._root);
  }

  /**
   * The last 32 bytes of the file: a ctime-style build date, e.g.
   * "Fri Nov 12 16:10:23 1999" and a newline, padded with NULs.
   */

  var BuildStamp = Motn.BuildStamp = (function() {
    function BuildStamp(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    BuildStamp.prototype._read = function() {
      this.text = KaitaiStream.bytesToStr(KaitaiStream.bytesTerminate(this._io.readBytes(32), 0, false), "ASCII");
    }

    /**
     * The stamp text up to its first NUL.
     */

    return BuildStamp;
  })();

  /**
   * One track: a bone's channel and axis, with its keys gathered from
   * blocks 2-5. Reads no bytes itself.
   */

  var Channel = Motn.Channel = (function() {
    function Channel(_io, _parent, _root, iChannel) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.iChannel = iChannel;

      this._read();
    }
    Channel.prototype._read = function() {
    }

    /**
     * The axis.
     */
    Object.defineProperty(Channel.prototype, 'axis', {
      get: function() {
        if (this._m_axis !== undefined)
          return this._m_axis;
        this._m_axis = KaitaiStream.mod(this.slot, 3);
        return this._m_axis;
      }
    });

    /**
     * The bone this track animates.
     */
    Object.defineProperty(Channel.prototype, 'boneId', {
      get: function() {
        if (this._m_boneId !== undefined)
          return this._m_boneId;
        this._m_boneId = this._parent.boneId;
        return this._m_boneId;
      }
    });

    /**
     * Position or rotation.
     */
    Object.defineProperty(Channel.prototype, 'channel', {
      get: function() {
        if (this._m_channel !== undefined)
          return this._m_channel;
        this._m_channel = (this.slot < 3 ? 0 : 1);
        return this._m_channel;
      }
    });

    /**
     * This track's block-4 entry.
     */
    Object.defineProperty(Channel.prototype, 'codes', {
      get: function() {
        if (this._m_codes !== undefined)
          return this._m_codes;
        this._m_codes = this._parent._parent._parent.codes[this.iTrack];
        return this._m_codes;
      }
    });

    /**
     * This track's block-3 entry.
     */
    Object.defineProperty(Channel.prototype, 'frames', {
      get: function() {
        if (this._m_frames !== undefined)
          return this._m_frames;
        this._m_frames = this._parent._parent._parent.frames[this.iTrack];
        return this._m_frames;
      }
    });

    /**
     * Track number within the record (index into blocks 2-5).
     */
    Object.defineProperty(Channel.prototype, 'iTrack', {
      get: function() {
        if (this._m_iTrack !== undefined)
          return this._m_iTrack;
        this._m_iTrack = this._parent.ofsTrack + this.iChannel;
        return this._m_iTrack;
      }
    });

    /**
     * This track's keys with their block-5 words.
     */
    Object.defineProperty(Channel.prototype, 'keys', {
      get: function() {
        if (this._m_keys !== undefined)
          return this._m_keys;
        this._m_keys = this._parent._parent._parent.keys[this.iTrack].keys;
        return this._m_keys;
      }
    });

    /**
     * Number of keys, the implicit first and last included.
     */
    Object.defineProperty(Channel.prototype, 'numKeys', {
      get: function() {
        if (this._m_numKeys !== undefined)
          return this._m_numKeys;
        this._m_numKeys = this._parent._parent._parent.numInnerKeys[this.iTrack] + 2;
        return this._m_numKeys;
      }
    });

    /**
     * Which channel bit this is, 0 = pos x ... 5 = rot z.
     */
    Object.defineProperty(Channel.prototype, 'slot', {
      get: function() {
        if (this._m_slot !== undefined)
          return this._m_slot;
        this._m_slot = (this.iChannel < this._parent.numUptoPosX ? 0 : (this.iChannel < this._parent.numUptoPosY ? 1 : (this.iChannel < this._parent.numUptoPosZ ? 2 : (this.iChannel < this._parent.numUptoRotX ? 3 : (this.iChannel < this._parent.numUptoRotY ? 4 : 5)))));
        return this._m_slot;
      }
    });

    /**
     * Position among the bone's channels.
     */

    return Channel;
  })();

  /**
   * Block 1, exactly `ofs_block2 - 12` bytes.
   */

  var ChannelList = Motn.ChannelList = (function() {
    function ChannelList(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    ChannelList.prototype._read = function() {
      this.channelSets = [];
      var i = 0;
      do {
        var _ = new ChannelSet(this._io, this, this._root, (i == 0 ? 0 : this.channelSets[i - 1].ofsTrackEnd));
        this.channelSets.push(_);
        i++;
      } while (!(_.isTerminator));
      if (!(this._io.isEof())) {
        this.checkBlock1End = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkBlock1End, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkBlock1End, this._io, "/types/channel_list/seq/1");
        }
      }
    }

    /**
     * Number of animated bones (the terminator excluded).
     */
    Object.defineProperty(ChannelList.prototype, 'numBones', {
      get: function() {
        if (this._m_numBones !== undefined)
          return this._m_numBones;
        this._m_numBones = this.channelSets.length - 1;
        return this._m_numBones;
      }
    });

    /**
     * One word per bone; the last is the 0 terminator.
     */

    /**
     * Never valid; present only when words follow the terminator before `ofs_block2`.
     */

    return ChannelList;
  })();

  /**
   * One block-1 word, the channels animated on one bone.
   */

  var ChannelSet = Motn.ChannelSet = (function() {
    function ChannelSet(_io, _parent, _root, ofsTrack) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.ofsTrack = ofsTrack;

      this._read();
    }
    ChannelSet.prototype._read = function() {
      this.raw = this._io.readU2le();
      if ((this.raw & 7) != 0) {
        this.checkReservedBits = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkReservedBits, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkReservedBits, this._io, "/types/channel_set/seq/1");
        }
      }
    }

    /**
     * Bone (node) id, 0-127; ids ascend within a record.
     */
    Object.defineProperty(ChannelSet.prototype, 'boneId', {
      get: function() {
        if (this._m_boneId !== undefined)
          return this._m_boneId;
        this._m_boneId = this.raw >>> 9;
        return this._m_boneId;
      }
    });

    /**
     * The tracks of this bone, in file order.
     */
    Object.defineProperty(ChannelSet.prototype, 'channels', {
      get: function() {
        if (this._m_channels !== undefined)
          return this._m_channels;
        this._m_channels = [];
        for (var i = 0; i < this.numChannels; i++) {
          this._m_channels.push(new Channel(this._io, this, this._root, i));
        }
        return this._m_channels;
      }
    });

    /**
     * Channel bit 0x100.
     */
    Object.defineProperty(ChannelSet.prototype, 'hasPosX', {
      get: function() {
        if (this._m_hasPosX !== undefined)
          return this._m_hasPosX;
        this._m_hasPosX = (this.raw & 256) != 0;
        return this._m_hasPosX;
      }
    });

    /**
     * Channel bit 0x80.
     */
    Object.defineProperty(ChannelSet.prototype, 'hasPosY', {
      get: function() {
        if (this._m_hasPosY !== undefined)
          return this._m_hasPosY;
        this._m_hasPosY = (this.raw & 128) != 0;
        return this._m_hasPosY;
      }
    });

    /**
     * Channel bit 0x40.
     */
    Object.defineProperty(ChannelSet.prototype, 'hasPosZ', {
      get: function() {
        if (this._m_hasPosZ !== undefined)
          return this._m_hasPosZ;
        this._m_hasPosZ = (this.raw & 64) != 0;
        return this._m_hasPosZ;
      }
    });

    /**
     * Channel bit 0x20.
     */
    Object.defineProperty(ChannelSet.prototype, 'hasRotX', {
      get: function() {
        if (this._m_hasRotX !== undefined)
          return this._m_hasRotX;
        this._m_hasRotX = (this.raw & 32) != 0;
        return this._m_hasRotX;
      }
    });

    /**
     * Channel bit 0x10.
     */
    Object.defineProperty(ChannelSet.prototype, 'hasRotY', {
      get: function() {
        if (this._m_hasRotY !== undefined)
          return this._m_hasRotY;
        this._m_hasRotY = (this.raw & 16) != 0;
        return this._m_hasRotY;
      }
    });

    /**
     * Channel bit 0x08.
     */
    Object.defineProperty(ChannelSet.prototype, 'hasRotZ', {
      get: function() {
        if (this._m_hasRotZ !== undefined)
          return this._m_hasRotZ;
        this._m_hasRotZ = (this.raw & 8) != 0;
        return this._m_hasRotZ;
      }
    });

    /**
     * The 0 word ends block 1.
     */
    Object.defineProperty(ChannelSet.prototype, 'isTerminator', {
      get: function() {
        if (this._m_isTerminator !== undefined)
          return this._m_isTerminator;
        this._m_isTerminator = this.raw == 0;
        return this._m_isTerminator;
      }
    });

    /**
     * Number of channels (tracks) of this bone.
     */
    Object.defineProperty(ChannelSet.prototype, 'numChannels', {
      get: function() {
        if (this._m_numChannels !== undefined)
          return this._m_numChannels;
        this._m_numChannels = this.numUptoRotY + (this.raw >>> 3 & 1);
        return this._m_numChannels;
      }
    });

    /**
     * Set channel bits up to and including pos x.
     */
    Object.defineProperty(ChannelSet.prototype, 'numUptoPosX', {
      get: function() {
        if (this._m_numUptoPosX !== undefined)
          return this._m_numUptoPosX;
        this._m_numUptoPosX = this.raw >>> 8 & 1;
        return this._m_numUptoPosX;
      }
    });

    /**
     * Set channel bits up to and including pos y.
     */
    Object.defineProperty(ChannelSet.prototype, 'numUptoPosY', {
      get: function() {
        if (this._m_numUptoPosY !== undefined)
          return this._m_numUptoPosY;
        this._m_numUptoPosY = this.numUptoPosX + (this.raw >>> 7 & 1);
        return this._m_numUptoPosY;
      }
    });

    /**
     * Set channel bits up to and including pos z.
     */
    Object.defineProperty(ChannelSet.prototype, 'numUptoPosZ', {
      get: function() {
        if (this._m_numUptoPosZ !== undefined)
          return this._m_numUptoPosZ;
        this._m_numUptoPosZ = this.numUptoPosY + (this.raw >>> 6 & 1);
        return this._m_numUptoPosZ;
      }
    });

    /**
     * Set channel bits up to and including rot x.
     */
    Object.defineProperty(ChannelSet.prototype, 'numUptoRotX', {
      get: function() {
        if (this._m_numUptoRotX !== undefined)
          return this._m_numUptoRotX;
        this._m_numUptoRotX = this.numUptoPosZ + (this.raw >>> 5 & 1);
        return this._m_numUptoRotX;
      }
    });

    /**
     * Set channel bits up to and including rot y.
     */
    Object.defineProperty(ChannelSet.prototype, 'numUptoRotY', {
      get: function() {
        if (this._m_numUptoRotY !== undefined)
          return this._m_numUptoRotY;
        this._m_numUptoRotY = this.numUptoRotX + (this.raw >>> 4 & 1);
        return this._m_numUptoRotY;
      }
    });

    /**
     * Number of the first track after this bone.
     */
    Object.defineProperty(ChannelSet.prototype, 'ofsTrackEnd', {
      get: function() {
        if (this._m_ofsTrackEnd !== undefined)
          return this._m_ofsTrackEnd;
        this._m_ofsTrackEnd = this.ofsTrack + this.numChannels;
        return this._m_ofsTrackEnd;
      }
    });

    /**
     * `bone_id << 9 | channel bits`. Bits 0-2 are 0 in every record
     * (ShenmueDKPy calls them scale x/y/z; no record uses them).
     */

    /**
     * Never valid; present only when bits 0-2 are set. What such
     * channels would store is unknown, so they are rejected rather than
     * misread.
     */

    /**
     * Number of the first track of this bone (tracks of earlier bones come first).
     */

    return ChannelSet;
  })();

  /**
   * The data section: records back to back (2-byte aligned, no padding
   * between them) up to the build stamp.
   */

  var DataSection = Motn.DataSection = (function() {
    function DataSection(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    DataSection.prototype._read = function() {
      this.records = [];
      var i = 0;
      do {
        var _ = new Record(this._io, this, this._root, this._io.pos);
        this.records.push(_);
        i++;
      } while (!(this._io.pos >= this._root._io.size - this._root.lenTrailer));
      if (this._io.pos != this._root._io.size - this._root.lenTrailer) {
        this.checkDataEnd = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkDataEnd, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkDataEnd, this._io, "/types/data_section/seq/1");
        }
      }
      this.trailer = new BuildStamp(this._io, this, this._root);
    }

    /**
     * Every record in file order, referenced or not.
     */

    /**
     * Never valid; present only when the last record does not end exactly at the build stamp.
     */

    /**
     * The 32-byte build stamp.
     */

    return DataSection;
  })();

  /**
   * One sequence table entry: a named motion. Entries may share a record
   * (several entries with the same `ofs_record_rel`).
   * @see {@link https://github.com/Shenmue-Mods/Knowledgebase/blob/ad31eeb8c09aee4c7187679ea6706c909ba8f2e8/Whats_Shenmue/MOTION_BIN_File_Structure.md|Shenmue-Mods Knowledgebase, MOTION.BIN file structure}
   */

  var Entry = Motn.Entry = (function() {
    function Entry(_io, _parent, _root, index) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.index = index;

      this._read();
    }
    Entry.prototype._read = function() {
      this.ofsRecordRel = this._io.readU4le();
      this.ofsExtra = this._io.readU4le();
    }

    /**
     * This entry's extra-data block (possibly shared with other entries).
     */
    Object.defineProperty(Entry.prototype, 'extra', {
      get: function() {
        if (this._m_extra !== undefined)
          return this._m_extra;
        var io = this._root._io;
        var _pos = io.pos;
        io.seek(this.ofsExtra);
        this._m_extra = new ExtraBlock(io, this, this._root, this.ofsExtra);
        io.seek(_pos);
        return this._m_extra;
      }
    });

    /**
     * The sequence name, e.g. `A_WALK_L_02`.
     */
    Object.defineProperty(Entry.prototype, 'name', {
      get: function() {
        if (this._m_name !== undefined)
          return this._m_name;
        var io = this._root._io;
        var _pos = io.pos;
        io.seek(this._root.ofsNames[this.index]);
        this._m_name = KaitaiStream.bytesToStr(io.readBytesTerm(0, false, true, true), "ASCII");
        io.seek(_pos);
        return this._m_name;
      }
    });

    /**
     * Absolute offset of the record.
     */
    Object.defineProperty(Entry.prototype, 'ofsRecord', {
      get: function() {
        if (this._m_ofsRecord !== undefined)
          return this._m_ofsRecord;
        this._m_ofsRecord = this._root.header.ofsData + this.ofsRecordRel;
        return this._m_ofsRecord;
      }
    });

    /**
     * The motion record this entry names.
     */
    Object.defineProperty(Entry.prototype, 'record', {
      get: function() {
        if (this._m_record !== undefined)
          return this._m_record;
        var io = this._root._io;
        var _pos = io.pos;
        io.seek(this.ofsRecord);
        this._m_record = new Record(io, this, this._root, this.ofsRecord);
        io.seek(_pos);
        return this._m_record;
      }
    });

    /**
     * Offset of the record, relative to the data section (`header.ofs_data`).
     */

    /**
     * Absolute offset of this entry's extra-data block (commands and
     * events), inside the region between the sequence table and the name
     * table. Unlike `ofs_record_rel`, this one is not relative.
     */

    /**
     * Position of this entry in the table.
     */

    return Entry;
  })();

  /**
   * One extra-data block: a 12-byte header, a list of fixed-size
   * commands ended by opcode 0 (end of block) or opcode 8 (an event list
   * follows), then for opcode 8 the events up to a zero word. The length
   * of a block is not stored: it ends where its commands or events end.
   * Where an opcode or an event type of unknown size occurs, the rest of
   * the block, up to the next block, is kept as `tail` rather than
   * guessed.
   */

  var ExtraBlock = Motn.ExtraBlock = (function() {
    function ExtraBlock(_io, _parent, _root, ofsBlock) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.ofsBlock = ofsBlock;

      this._read();
    }
    ExtraBlock.prototype._read = function() {
      this.flags = this._io.readU4le();
      this.unknown04 = this._io.readU4le();
      this.unknown08 = this._io.readU4le();
      this.commands = [];
      var i = 0;
      do {
        var _ = new ExtraCommand(this._io, this, this._root, this._io.pos);
        this.commands.push(_);
        i++;
      } while (!( ((_.isEnd) || (_.isEventList) || (!(_.isKnown))) ));
      if (this.commands[this.commands.length - 1].isEventList) {
        this.events = [];
        var i = 0;
        do {
          var _ = new ExtraEvent(this._io, this, this._root, this._io.pos);
          this.events.push(_);
          i++;
        } while (!( ((_.isTerminator) || (!(_.isKnownType))) ));
      }
      if ( ((this.hasTail) && (this._io.pos > this.ofsNextBlock)) ) {
        this.checkTailStart = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkTailStart, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkTailStart, this._io, "/types/extra_block/seq/5");
        }
      }
      if (this.hasTail) {
        this.tail = this._io.readBytes(this.ofsNextBlock - this._io.pos);
      }
    }

    /**
     * The block contains something of unknown size, so its end comes from the next block.
     */
    Object.defineProperty(ExtraBlock.prototype, 'hasTail', {
      get: function() {
        if (this._m_hasTail !== undefined)
          return this._m_hasTail;
        this._m_hasTail =  ((!(this.commands[this.commands.length - 1].isKnown)) || ( ((this.commands[this.commands.length - 1].isEventList) && (!(this.events[this.events.length - 1].isTerminator))) )) ;
        return this._m_hasTail;
      }
    });

    /**
     * Every command and event of the block has a known size.
     */
    Object.defineProperty(ExtraBlock.prototype, 'isComplete', {
      get: function() {
        if (this._m_isComplete !== undefined)
          return this._m_isComplete;
        this._m_isComplete = !(this.hasTail);
        return this._m_isComplete;
      }
    });

    /**
     * The scan over the sequence table behind `ofs_next_block` (reads no bytes).
     */
    Object.defineProperty(ExtraBlock.prototype, 'nextBlock', {
      get: function() {
        if (this._m_nextBlock !== undefined)
          return this._m_nextBlock;
        var _pos = this._io.pos;
        this._io.seek(this.ofsBlock);
        this._m_nextBlock = new NextBlockScan(this._io, this, this._root, this.ofsBlock);
        this._io.seek(_pos);
        return this._m_nextBlock;
      }
    });

    /**
     * Absolute offset just past this block.
     */
    Object.defineProperty(ExtraBlock.prototype, 'ofsEnd', {
      get: function() {
        if (this._m_ofsEnd !== undefined)
          return this._m_ofsEnd;
        this._m_ofsEnd = (this.hasTail ? this.ofsNextBlock : (this.commands[this.commands.length - 1].isEventList ? this.events[this.events.length - 1].ofsEnd : this.commands[this.commands.length - 1].ofsEnd));
        return this._m_ofsEnd;
      }
    });

    /**
     * Absolute offset of the next block: the smallest entry `ofs_extra`
     * above this block's, or the name table. Only needed for a `tail`.
     */
    Object.defineProperty(ExtraBlock.prototype, 'ofsNextBlock', {
      get: function() {
        if (this._m_ofsNextBlock !== undefined)
          return this._m_ofsNextBlock;
        this._m_ofsNextBlock = this.nextBlock.best;
        return this._m_ofsNextBlock;
      }
    });

    /**
     * A bitfield of unknown meaning (e.g. 0x121, 0x1840e1, 0x200121; 0 in
     * 64 of the retail file's blocks).
     */

    /**
     * Usually 0 (sometimes 0x7f, 0x40000, ...); meaning unknown.
     */

    /**
     * Usually 0; meaning unknown.
     */

    /**
     * The commands, up to the end or event-list command.
     */

    /**
     * The events, up to the zero word that ends them.
     */

    /**
     * Never valid; present only when an unknown opcode or event type lies past the next block.
     */

    /**
     * The rest of the block after an opcode or event type whose size is
     * not known (0x19, 0x2e, 0x2f and 0x30 in the retail file), up to the
     * next block; not decoded.
     */

    /**
     * Absolute offset of this block.
     */

    return ExtraBlock;
  })();

  /**
   * One command of an extra-data block. Its size comes from a 32-entry
   * table indexed by `opcode & 0x1f` (published as `count_lut_1` in
   * ShenmueDKPy); opcodes 0 and 8 are one word each.
   */

  var ExtraCommand = Motn.ExtraCommand = (function() {
    function ExtraCommand(_io, _parent, _root, ofs) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.ofs = ofs;

      this._read();
    }
    ExtraCommand.prototype._read = function() {
      this.opcode = this._io.readU1();
      if (this.isKnown) {
        this.operands = this._io.readBytes(this.lenCommand - 1);
      }
    }

    /**
     * Command size in bytes by `opcode & 0x1f`; 0 = unknown.
     */
    Object.defineProperty(ExtraCommand.prototype, 'commandSizes', {
      get: function() {
        if (this._m_commandSizes !== undefined)
          return this._m_commandSizes;
        this._m_commandSizes = new Uint8Array([12, 4, 8, 16, 20, 12, 8, 4, 0, 16, 8, 12, 4, 4, 16, 8, 2, 8, 4, 4, 4, 4, 4, 4, 4, 4, 8, 8, 4, 0, 0, 0]);
        return this._m_commandSizes;
      }
    });

    /**
     * Opcode 0 ends the block (the word 0).
     */
    Object.defineProperty(ExtraCommand.prototype, 'isEnd', {
      get: function() {
        if (this._m_isEnd !== undefined)
          return this._m_isEnd;
        this._m_isEnd = this.opcode == 0;
        return this._m_isEnd;
      }
    });

    /**
     * Opcode 8 (the word 8) starts the event list.
     */
    Object.defineProperty(ExtraCommand.prototype, 'isEventList', {
      get: function() {
        if (this._m_isEventList !== undefined)
          return this._m_isEventList;
        this._m_isEventList = this.opcode == 8;
        return this._m_isEventList;
      }
    });

    /**
     * The size of this command is known.
     */
    Object.defineProperty(ExtraCommand.prototype, 'isKnown', {
      get: function() {
        if (this._m_isKnown !== undefined)
          return this._m_isKnown;
        this._m_isKnown = this.lenCommand != 0;
        return this._m_isKnown;
      }
    });

    /**
     * Size of this command in bytes, 0 if unknown.
     */
    Object.defineProperty(ExtraCommand.prototype, 'lenCommand', {
      get: function() {
        if (this._m_lenCommand !== undefined)
          return this._m_lenCommand;
        this._m_lenCommand = ( ((this.isEnd) || (this.isEventList))  ? 4 : this.commandSizes[this.opcode & 31]);
        return this._m_lenCommand;
      }
    });

    /**
     * Absolute offset just past this command.
     */
    Object.defineProperty(ExtraCommand.prototype, 'ofsEnd', {
      get: function() {
        if (this._m_ofsEnd !== undefined)
          return this._m_ofsEnd;
        this._m_ofsEnd = this.ofs + (this.isKnown ? this.lenCommand : 1);
        return this._m_ofsEnd;
      }
    });

    /**
     * The command's first byte.
     */

    /**
     * The rest of the command (3 zero bytes for opcodes 0 and 8); not decoded.
     */

    /**
     * Absolute offset of the command.
     */

    return ExtraCommand;
  })();

  /**
   * One event of an extra-data block: frame, type, parameter and an
   * argument whose size depends on the type. The sizes below hold for
   * every block of the retail file in which the type occurs and whose
   * events end exactly at the block end; other types have no known size.
   * Type 4 with param 5 looks like a footstep event (in A_WALK_L_02 its
   * argument's first byte alternates 0 and 1 half a cycle apart).
   */

  var ExtraEvent = Motn.ExtraEvent = (function() {
    function ExtraEvent(_io, _parent, _root, ofs) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.ofs = ofs;

      this._read();
    }
    ExtraEvent.prototype._read = function() {
      this.frame = this._io.readU2le();
      this.eventType = this._io.readU1();
      this.param = this._io.readU1();
      if ( ((!(this.isTerminator)) && (this.isKnownType)) ) {
        this.arg = this._io.readBytes(this.lenArg);
      }
    }

    /**
     * The argument size of this type is known.
     */
    Object.defineProperty(ExtraEvent.prototype, 'isKnownType', {
      get: function() {
        if (this._m_isKnownType !== undefined)
          return this._m_isKnownType;
        this._m_isKnownType = this.lenArg >= 0;
        return this._m_isKnownType;
      }
    });

    /**
     * The zero word that ends the event list.
     */
    Object.defineProperty(ExtraEvent.prototype, 'isTerminator', {
      get: function() {
        if (this._m_isTerminator !== undefined)
          return this._m_isTerminator;
        this._m_isTerminator =  ((this.frame == 0) && (this.eventType == 0) && (this.param == 0)) ;
        return this._m_isTerminator;
      }
    });

    /**
     * Argument size of this event type in bytes; -1 if not known.
     */
    Object.defineProperty(ExtraEvent.prototype, 'lenArg', {
      get: function() {
        if (this._m_lenArg !== undefined)
          return this._m_lenArg;
        this._m_lenArg = (this.eventType == 10 ? 12 : ( ((this.eventType == 0) || (this.eventType == 3) || (this.eventType == 26))  ? 8 : ( ((this.eventType == 1) || (this.eventType == 2) || (this.eventType == 8) || (this.eventType == 9) || (this.eventType == 13) || (this.eventType == 16) || (this.eventType == 45))  ? 0 : ( ((this.eventType == 4) || (this.eventType == 5) || (this.eventType == 6) || (this.eventType == 11) || (this.eventType == 14) || (this.eventType == 18) || (this.eventType == 19) || (this.eventType == 20) || (this.eventType == 22) || (this.eventType == 23) || (this.eventType == 24) || (this.eventType == 29) || (this.eventType == 30) || (this.eventType == 32))  ? 4 : -1))));
        return this._m_lenArg;
      }
    });

    /**
     * Absolute offset just past this event.
     */
    Object.defineProperty(ExtraEvent.prototype, 'ofsEnd', {
      get: function() {
        if (this._m_ofsEnd !== undefined)
          return this._m_ofsEnd;
        this._m_ofsEnd = (this.ofs + 4) + ( ((this.isTerminator) || (!(this.isKnownType)))  ? 0 : this.lenArg);
        return this._m_ofsEnd;
      }
    });

    /**
     * Frame at which the event fires (almost always non-decreasing within a block).
     */

    /**
     * The event type; it decides the argument size.
     */

    /**
     * A parameter of the event; meaning unknown.
     */

    /**
     * The argument, `len_arg` bytes; not decoded.
     */

    /**
     * Absolute offset of the event.
     */

    return ExtraEvent;
  })();

  /**
   * The extra-data region: blocks back to back from the end of the
   * sequence table to the name table.
   */

  var ExtraRegion = Motn.ExtraRegion = (function() {
    function ExtraRegion(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    ExtraRegion.prototype._read = function() {
      this.blocks = [];
      var i = 0;
      do {
        var _ = new ExtraBlock(this._io, this, this._root, (i == 0 ? this._root.ofsExtraRegion : this.blocks[i - 1].ofsEnd));
        this.blocks.push(_);
        i++;
      } while (!(_.ofsEnd >= this._root.header.ofsNameTable));
      if (this._io.pos != this._root.header.ofsNameTable) {
        this.checkRegionEnd = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkRegionEnd, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkRegionEnd, this._io, "/types/extra_region/seq/1");
        }
      }
    }

    /**
     * Every block in file order.
     */

    /**
     * Never valid; present only when the last block does not end exactly at the name table.
     */

    return ExtraRegion;
  })();

  /**
   * File header; all offsets are absolute.
   */

  var FileHeader = Motn.FileHeader = (function() {
    function FileHeader(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    FileHeader.prototype._read = function() {
      this.ofsSequenceTable = this._io.readU4le();
      if (!(this.ofsSequenceTable >= 32)) {
        throw new KaitaiStream.ValidationLessThanError(32, this.ofsSequenceTable, this._io, "/types/file_header/seq/0");
      }
      if (!(this.ofsSequenceTable <= this._root._io.size)) {
        throw new KaitaiStream.ValidationGreaterThanError(this._root._io.size, this.ofsSequenceTable, this._io, "/types/file_header/seq/0");
      }
      this.ofsNameTable = this._io.readU4le();
      if (!(this.ofsNameTable >= this.ofsSequenceTable)) {
        throw new KaitaiStream.ValidationLessThanError(this.ofsSequenceTable, this.ofsNameTable, this._io, "/types/file_header/seq/1");
      }
      if (!(this.ofsNameTable <= this._root._io.size)) {
        throw new KaitaiStream.ValidationGreaterThanError(this._root._io.size, this.ofsNameTable, this._io, "/types/file_header/seq/1");
      }
      this.ofsData = this._io.readU4le();
      if (!(this.ofsData >= this.ofsNameTable)) {
        throw new KaitaiStream.ValidationLessThanError(this.ofsNameTable, this.ofsData, this._io, "/types/file_header/seq/2");
      }
      if (!(this.ofsData <= this._root._io.size)) {
        throw new KaitaiStream.ValidationGreaterThanError(this._root._io.size, this.ofsData, this._io, "/types/file_header/seq/2");
      }
      this.attributes = this._io.readU4le();
      if ((this.attributes & 4095) == 0) {
        this.checkNumEntries = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkNumEntries, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkNumEntries, this._io, "/types/file_header/seq/4");
        }
      }
      this.lenFile = this._io.readU4le();
      if (!(this.lenFile == this._root._io.size)) {
        throw new KaitaiStream.ValidationNotEqualError(this._root._io.size, this.lenFile, this._io, "/types/file_header/seq/5");
      }
      this.reserved = this._io.readBytes(12);
    }

    /**
     * Bits 12-31 of `attributes`; their meaning is unknown.
     */
    Object.defineProperty(FileHeader.prototype, 'attributesHigh', {
      get: function() {
        if (this._m_attributesHigh !== undefined)
          return this._m_attributesHigh;
        this._m_attributesHigh = this.attributes >>> 12;
        return this._m_attributesHigh;
      }
    });

    /**
     * Number of entries in the sequence and name tables.
     */
    Object.defineProperty(FileHeader.prototype, 'numEntries', {
      get: function() {
        if (this._m_numEntries !== undefined)
          return this._m_numEntries;
        this._m_numEntries = (this.attributes & 4095) - 1;
        return this._m_numEntries;
      }
    });

    /**
     * Absolute offset of the sequence table; 0x20 (right after this header) in the retail file.
     */

    /**
     * Absolute offset of the name pointer table.
     */

    /**
     * Absolute offset of the data section; the sequence table's record
     * offsets are relative to it.
     */

    /**
     * The entry count plus one in bits 0-11 (0x618 = 1,559 entries in the
     * retail file). No terminating entry is stored for the "plus one".
     * The bits above are kept as `attributes_high` (0 in the retail file).
     */

    /**
     * Never valid: present only when the low 12 bits of `attributes` are
     * 0, which would mean -1 entries. (Checks in this spec take this form,
     * an `if` on the violation and a `valid` no empty read can meet,
     * because the compiler's Nim target does not implement `valid: expr`.)
     */

    /**
     * Length of the whole file in bytes.
     */

    /**
     * Header padding: 12 zero bytes up to 0x20, where the sequence table
     * starts in the retail file.
     */

    return FileHeader;
  })();

  /**
   * One key of one track.
   * @see {@link https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md|DashGL Tool-ShenmueMotn, README (the block layout)}
   * @see {@link https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp|ShenmueDK, motn.cpp (reader)}
   */

  var Key = Motn.Key = (function() {
    function Key(_io, _parent, _root, iTrack, iKey) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.iTrack = iTrack;
      this.iKey = iKey;

      this._read();
    }
    Key.prototype._read = function() {
      this.words = [];
      for (var i = 0; i < this.code; i++) {
        this.words.push(this._io.readU2le());
      }
    }

    /**
     * The 2-bit code from block 4, which is also the number of words.
     */
    Object.defineProperty(Key.prototype, 'code', {
      get: function() {
        if (this._m_code !== undefined)
          return this._m_code;
        this._m_code = this._parent._parent.codes[this.iTrack].packed[Math.floor(this.iKey / 4)] >>> 6 - 2 * KaitaiStream.mod(this.iKey, 4) & 3;
        return this._m_code;
      }
    });

    /**
     * The frame of this key.
     */
    Object.defineProperty(Key.prototype, 'frame', {
      get: function() {
        if (this._m_frame !== undefined)
          return this._m_frame;
        this._m_frame = (this.iKey == 0 ? 0 : (this.iKey == this._parent._parent.numInnerKeys[this.iTrack] + 1 ? this._parent._parent._parent.numFrames - 1 : this._parent._parent.frames[this.iTrack].inner[this.iKey - 1]));
        return this._m_frame;
      }
    });

    /**
     * The code as a name.
     */
    Object.defineProperty(Key.prototype, 'interpolation', {
      get: function() {
        if (this._m_interpolation !== undefined)
          return this._m_interpolation;
        this._m_interpolation = this.code;
        return this._m_interpolation;
      }
    });

    /**
     * Incoming slope per second, binary16 bits.
     */
    Object.defineProperty(Key.prototype, 'slopeInWord', {
      get: function() {
        if (this._m_slopeInWord !== undefined)
          return this._m_slopeInWord;
        if (this.code >= 2) {
          this._m_slopeInWord = this.words[0];
        }
        return this._m_slopeInWord;
      }
    });

    /**
     * Outgoing slope per second, binary16 bits.
     */
    Object.defineProperty(Key.prototype, 'slopeOutWord', {
      get: function() {
        if (this._m_slopeOutWord !== undefined)
          return this._m_slopeOutWord;
        if (this.code >= 2) {
          this._m_slopeOutWord = this.words[this.code - 2];
        }
        return this._m_slopeOutWord;
      }
    });

    /**
     * The value, binary16 bits.
     */
    Object.defineProperty(Key.prototype, 'valueWord', {
      get: function() {
        if (this._m_valueWord !== undefined)
          return this._m_valueWord;
        if (this.code != 0) {
          this._m_valueWord = this.words[this.code - 1];
        }
        return this._m_valueWord;
      }
    });

    /**
     * The key's binary16 words: the value is always the last word; with
     * code 3 the first two are the in and out slopes, with code 2 the
     * first is the slope on both sides.
     */

    /**
     * Track number.
     */

    /**
     * Key number within the track.
     */

    return Key;
  })();

  /**
   * Blocks 1-5 of a keyframed record. Each block must end where the next
   * one is declared to start (after its alignment byte, if any); a record
   * where they do not is rejected at the `*_end` check that fails.
   * @see {@link https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md|DashGL Tool-ShenmueMotn, README (the block layout)}
   * @see {@link https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp|ShenmueDK, motn.cpp (reader)}
   */

  var KeyframedBody = Motn.KeyframedBody = (function() {
    function KeyframedBody(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    KeyframedBody.prototype._read = function() {
      this.ofsBlock2 = this._io.readU2le();
      if (!(this.ofsBlock2 >= 14)) {
        throw new KaitaiStream.ValidationLessThanError(14, this.ofsBlock2, this._io, "/types/keyframed_body/seq/0");
      }
      this.ofsBlock3 = this._io.readU2le();
      if (!(this.ofsBlock3 >= this.ofsBlock2)) {
        throw new KaitaiStream.ValidationLessThanError(this.ofsBlock2, this.ofsBlock3, this._io, "/types/keyframed_body/seq/1");
      }
      this.ofsBlock4 = this._io.readU2le();
      if (!(this.ofsBlock4 >= this.ofsBlock3)) {
        throw new KaitaiStream.ValidationLessThanError(this.ofsBlock3, this.ofsBlock4, this._io, "/types/keyframed_body/seq/2");
      }
      this.ofsBlock5 = this._io.readU2le();
      if (!(this.ofsBlock5 >= this.ofsBlock4)) {
        throw new KaitaiStream.ValidationLessThanError(this.ofsBlock4, this.ofsBlock5, this._io, "/types/keyframed_body/seq/3");
      }
      this._raw_block1 = this._io.readBytes(this.ofsBlock2 - 12);
      var _io__raw_block1 = new KaitaiStream(this._raw_block1);
      this.block1 = new ChannelList(_io__raw_block1, this, this._root);
      this.numInnerKeys = [];
      for (var i = 0; i < this.numTracks; i++) {
        switch (this._parent.frameInfo >>> 15) {
        case 0:
          this.numInnerKeys.push(this._io.readU1());
          break;
        case 1:
          this.numInnerKeys.push(this._io.readU2le());
          break;
        }
      }
      if ( ((this.hasU2Frames) && (KaitaiStream.mod(this._io.pos - this._parent.ofsRecord, 2) != 0)) ) {
        this.padBlock3 = this._io.readU1();
        if (!(this.padBlock3 == 0)) {
          throw new KaitaiStream.ValidationNotEqualError(0, this.padBlock3, this._io, "/types/keyframed_body/seq/6");
        }
      }
      if (this._io.pos != this._parent.ofsRecord + this.ofsBlock3) {
        this.checkBlock2End = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkBlock2End, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkBlock2End, this._io, "/types/keyframed_body/seq/7");
        }
      }
      this.frames = [];
      for (var i = 0; i < this.numTracks; i++) {
        this.frames.push(new TrackFrames(this._io, this, this._root, i));
      }
      if (this._io.pos != this._parent.ofsRecord + this.ofsBlock4) {
        this.checkBlock3End = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkBlock3End, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkBlock3End, this._io, "/types/keyframed_body/seq/9");
        }
      }
      this.codes = [];
      for (var i = 0; i < this.numTracks; i++) {
        this.codes.push(new TrackCodes(this._io, this, this._root, i));
      }
      if (KaitaiStream.mod(this._io.pos - this._parent.ofsRecord, 2) != 0) {
        this.padBlock5 = this._io.readU1();
        if (!(this.padBlock5 == 0)) {
          throw new KaitaiStream.ValidationNotEqualError(0, this.padBlock5, this._io, "/types/keyframed_body/seq/11");
        }
      }
      if (this._io.pos != this._parent.ofsRecord + this.ofsBlock5) {
        this.checkBlock4End = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkBlock4End, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkBlock4End, this._io, "/types/keyframed_body/seq/12");
        }
      }
      this.keys = [];
      for (var i = 0; i < this.numTracks; i++) {
        this.keys.push(new TrackKeys(this._io, this, this._root, i));
      }
    }

    /**
     * Block 3 holds u2 frame numbers.
     */
    Object.defineProperty(KeyframedBody.prototype, 'hasU2Frames', {
      get: function() {
        if (this._m_hasU2Frames !== undefined)
          return this._m_hasU2Frames;
        this._m_hasU2Frames = this._parent.numFrames > 255;
        return this._m_hasU2Frames;
      }
    });

    /**
     * Number of tracks (set channel bits in block 1).
     */
    Object.defineProperty(KeyframedBody.prototype, 'numTracks', {
      get: function() {
        if (this._m_numTracks !== undefined)
          return this._m_numTracks;
        this._m_numTracks = this.block1.channelSets[this.block1.channelSets.length - 1].ofsTrackEnd;
        return this._m_numTracks;
      }
    });

    /**
     * Offset of block 2 (key counts), relative to the record.
     */

    /**
     * Offset of block 3 (intermediate key frame numbers), relative to the record.
     */

    /**
     * Offset of block 4 (key codes), relative to the record.
     */

    /**
     * Offset of block 5 (key words), relative to the record.
     */

    /**
     * Block 1, the animated channels of each bone, up to its 0 terminator.
     */

    /**
     * Block 2: per track, the number of intermediate keys. The track has
     * `num_inner_keys + 2` keys in all.
     */

    /**
     * Alignment byte before u2 frame numbers.
     */

    /**
     * Never valid; present only when block 2 does not end exactly at `ofs_block3`.
     */

    /**
     * Block 3, per track.
     */

    /**
     * Never valid; present only when block 3 does not end exactly at `ofs_block4`.
     */

    /**
     * Block 4, per track.
     */

    /**
     * Alignment byte before block 5.
     */

    /**
     * Never valid; present only when block 4 (and its alignment byte) does not end exactly at `ofs_block5`.
     */

    /**
     * Block 5, per track. It ends where the next record starts.
     */

    return KeyframedBody;
  })();

  /**
   * The NUL-terminated names after the pointer table, and the padding after them.
   */

  var NameStrings = Motn.NameStrings = (function() {
    function NameStrings(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    NameStrings.prototype._read = function() {
      this.names = [];
      for (var i = 0; i < this._root.header.numEntries; i++) {
        this.names.push(KaitaiStream.bytesToStr(this._io.readBytesTerm(0, false, true, true), "ASCII"));
      }
      if (this._io.pos > this._root.header.ofsData) {
        this.checkNamesEnd = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkNamesEnd, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkNamesEnd, this._io, "/types/name_strings/seq/1");
        }
      }
      this.padding = this._io.readBytes(this._root.header.ofsData - this._io.pos);
    }

    /**
     * The names in pointer-table order (the strings are contiguous).
     */

    /**
     * Never valid; present only when the names run past the data section offset.
     */

    /**
     * Zero bytes up to the data section, which starts 4-byte aligned (2
     * bytes in the retail file).
     */

    return NameStrings;
  })();

  /**
   * Finds the smallest entry `ofs_extra` above `ofs_block` (or the name
   * table offset if there is none) by a running minimum over the sequence
   * table; reads no bytes.
   */

  var NextBlockScan = Motn.NextBlockScan = (function() {
    function NextBlockScan(_io, _parent, _root, ofsBlock) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.ofsBlock = ofsBlock;

      this._read();
    }
    NextBlockScan.prototype._read = function() {
      this.steps = [];
      for (var i = 0; i < this._root.header.numEntries; i++) {
        this.steps.push(new NextBlockStep(this._io, this, this._root, this.ofsBlock, i, (i == 0 ? this._root.header.ofsNameTable : this.steps[i - 1].best)));
      }
    }

    /**
     * The next block's offset.
     */
    Object.defineProperty(NextBlockScan.prototype, 'best', {
      get: function() {
        if (this._m_best !== undefined)
          return this._m_best;
        this._m_best = (this.steps.length == 0 ? this._root.header.ofsNameTable : this.steps[this.steps.length - 1].best);
        return this._m_best;
      }
    });

    /**
     * One step per entry.
     */

    /**
     * Absolute offset of the block whose successor is wanted.
     */

    return NextBlockScan;
  })();

  /**
   * One step of `next_block_scan`.
   */

  var NextBlockStep = Motn.NextBlockStep = (function() {
    function NextBlockStep(_io, _parent, _root, ofsBlock, iEntry, prev) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.ofsBlock = ofsBlock;
      this.iEntry = iEntry;
      this.prev = prev;

      this._read();
    }
    NextBlockStep.prototype._read = function() {
    }

    /**
     * The minimum including this entry.
     */
    Object.defineProperty(NextBlockStep.prototype, 'best', {
      get: function() {
        if (this._m_best !== undefined)
          return this._m_best;
        this._m_best = ( ((this.candidate > this.ofsBlock) && (this.candidate < this.prev))  ? this.candidate : this.prev);
        return this._m_best;
      }
    });

    /**
     * This entry's extra-data offset.
     */
    Object.defineProperty(NextBlockStep.prototype, 'candidate', {
      get: function() {
        if (this._m_candidate !== undefined)
          return this._m_candidate;
        this._m_candidate = this._root.entries[this.iEntry].ofsExtra;
        return this._m_candidate;
      }
    });

    /**
     * Offset of the block being scanned for.
     */

    /**
     * Entry number.
     */

    /**
     * The minimum so far.
     */

    return NextBlockStep;
  })();

  /**
   * One axis's per-frame angles.
   */

  var PropAngleArray = Motn.PropAngleArray = (function() {
    function PropAngleArray(_io, _parent, _root, iNode, iAxis) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.iNode = iNode;
      this.iAxis = iAxis;

      this._read();
    }
    PropAngleArray.prototype._read = function() {
      if ( ((this.ofsAngles != 0) && (this._io.pos != this._parent._parent._parent.ofsRecord + this.ofsAngles)) ) {
        this.checkStart = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkStart, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkStart, this._io, "/types/prop_angle_array/seq/0");
        }
      }
      if (this.ofsAngles != 0) {
        this.samples = [];
        for (var i = 0; i < this._parent._parent.numSamples; i++) {
          this.samples.push(this._io.readS2le());
        }
      }
    }

    /**
     * Where the node says this array starts.
     */
    Object.defineProperty(PropAngleArray.prototype, 'ofsAngles', {
      get: function() {
        if (this._m_ofsAngles !== undefined)
          return this._m_ofsAngles;
        this._m_ofsAngles = this._parent._parent.nodes[this.iNode].rotation[this.iAxis].ofsAngles;
        return this._m_ofsAngles;
      }
    });

    /**
     * Never valid; present only when the angle array does not start at its node's `ofs_angles`.
     */

    /**
     * Angle per frame, 0x10000 = 360 degrees.
     */

    /**
     * Node number.
     */

    /**
     * Axis, 0 = x, 1 = y, 2 = z.
     */

    return PropAngleArray;
  })();

  /**
   * One rotation axis of a prop node.
   */

  var PropAngleAxis = Motn.PropAngleAxis = (function() {
    function PropAngleAxis(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    PropAngleAxis.prototype._read = function() {
      this.ofsAngles = this._io.readU2le();
      this.angle = this._io.readS2le();
    }

    /**
     * Offset (relative to the record) of the per-frame int16 angle
     * array (0x10000 = 360 degrees), or 0 if the axis has none.
     */

    /**
     * Constant angle, 0x10000 = 360 degrees (0x8000 = 180 degrees).
     */

    return PropAngleAxis;
  })();

  /**
   * A prop/object record (rig word 0xffff): an 8-byte header after the
   * rig word, `num_nodes` node records of 32 bytes, then each node's
   * arrays in node order (its scale array, then its x, y, z angle
   * arrays). Every array has `num_frames + 1` samples. The record is
   * therefore exactly `12 + 32 * num_nodes + sum over nodes of
   * (scale array ? 6 : 0) * (num_frames + 1) + (number of angle arrays)
   * * 2 * (num_frames + 1)` bytes (17 of 17 in the retail file); each
   * array must start at the offset its node names (`check_*` fields).
   */

  var PropBody = Motn.PropBody = (function() {
    function PropBody(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    PropBody.prototype._read = function() {
      this.unknown04 = this._io.readU2le();
      this.unknown06 = this._io.readU2le();
      this.numNodes = this._io.readU2le();
      this.unknown0a = this._io.readU2le();
      this.nodes = [];
      for (var i = 0; i < this.numNodes; i++) {
        this.nodes.push(new PropNode(this._io, this, this._root));
      }
      this.arrays = [];
      for (var i = 0; i < this.numNodes; i++) {
        this.arrays.push(new PropNodeArrays(this._io, this, this._root, i));
      }
    }

    /**
     * Samples per array (frames 0 .. num_frames).
     */
    Object.defineProperty(PropBody.prototype, 'numSamples', {
      get: function() {
        if (this._m_numSamples !== undefined)
          return this._m_numSamples;
        this._m_numSamples = this._parent.numFrames + 1;
        return this._m_numSamples;
      }
    });

    /**
     * 0x3c00 (binary16 1.0) in every prop record of the retail file; meaning unknown.
     */

    /**
     * 0 in every prop record of the retail file.
     */

    /**
     * Number of 32-byte node records that follow the header.
     */

    /**
     * 0 in every prop record of the retail file.
     */

    /**
     * The node records, from record offset 0x0C.
     */

    /**
     * The per-frame arrays of each node, in node order.
     */

    return PropBody;
  })();

  /**
   * One 32-byte node record of a prop record.
   */

  var PropNode = Motn.PropNode = (function() {
    function PropNode(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    PropNode.prototype._read = function() {
      this.ofsScales = this._io.readU2le();
      this.scale = [];
      for (var i = 0; i < 3; i++) {
        this.scale.push(this._io.readU2le());
      }
      this.rotation = [];
      for (var i = 0; i < 3; i++) {
        this.rotation.push(new PropAngleAxis(this._io, this, this._root));
      }
      this.position = [];
      for (var i = 0; i < 3; i++) {
        this.position.push(new PropPositionAxis(this._io, this, this._root));
      }
    }

    /**
     * Offset (relative to the record) of this node's per-frame scale
     * array, `num_frames + 1` samples of x, y, z binary16 scales, or 0
     * if the node has none.
     */

    /**
     * Constant scale x, y, z (binary16; 1.0 in the retail file).
     */

    /**
     * Rotation about x, y, z.
     */

    /**
     * Position x, y, z.
     */

    return PropNode;
  })();

  /**
   * The arrays of one prop node, in file order.
   */

  var PropNodeArrays = Motn.PropNodeArrays = (function() {
    function PropNodeArrays(_io, _parent, _root, iNode) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.iNode = iNode;

      this._read();
    }
    PropNodeArrays.prototype._read = function() {
      if ( ((this.node.position[0].ofsPositions != 0) || (this.node.position[1].ofsPositions != 0) || (this.node.position[2].ofsPositions != 0)) ) {
        this.checkPositionArray = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkPositionArray, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkPositionArray, this._io, "/types/prop_node_arrays/seq/0");
        }
      }
      if ( ((this.node.ofsScales != 0) && (this._io.pos != this._parent._parent.ofsRecord + this.node.ofsScales)) ) {
        this.checkScalesStart = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkScalesStart, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkScalesStart, this._io, "/types/prop_node_arrays/seq/1");
        }
      }
      if (this.node.ofsScales != 0) {
        this.scales = [];
        for (var i = 0; i < 3 * this._parent.numSamples; i++) {
          this.scales.push(this._io.readU2le());
        }
      }
      this.angles = [];
      for (var i = 0; i < 3; i++) {
        this.angles.push(new PropAngleArray(this._io, this, this._root, this.iNode, i));
      }
    }

    /**
     * The node record these arrays belong to.
     */
    Object.defineProperty(PropNodeArrays.prototype, 'node', {
      get: function() {
        if (this._m_node !== undefined)
          return this._m_node;
        this._m_node = this._parent.nodes[this.iNode];
        return this._m_node;
      }
    });

    /**
     * Never valid; present only when a position array offset is non-zero,
     * which no record of the retail file has, so the array's layout is unknown.
     */

    /**
     * Never valid; present only when the scale array does not start at `ofs_scales`.
     */

    /**
     * Per frame, scale x, y, z (binary16).
     */

    /**
     * The angle arrays of axes x, y, z (empty where the node has none).
     */

    /**
     * Node number.
     */

    return PropNodeArrays;
  })();

  /**
   * One position axis of a prop node.
   */

  var PropPositionAxis = Motn.PropPositionAxis = (function() {
    function PropPositionAxis(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    PropPositionAxis.prototype._read = function() {
      this.ofsPositions = this._io.readU2le();
      this.position = this._io.readU2le();
    }

    /**
     * 0 in every node of the retail file; by its place, the offset of a
     * per-frame position array. Such arrays are not known, so a
     * non-zero value is rejected (`prop_node_arrays.check_position_array`).
     */

    /**
     * Constant position, binary16 metres.
     */

    return PropPositionAxis;
  })();

  /**
   * One motion record. The first two words are common to all kinds; the
   * rest depends on `kind`.
   * @see {@link https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md|DashGL Tool-ShenmueMotn, README (the block layout)}
   * @see {@link https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp|ShenmueDK, motn.cpp (reader)}
   */

  var Record = Motn.Record = (function() {
    function Record(_io, _parent, _root, ofsRecord) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.ofsRecord = ofsRecord;

      this._read();
    }
    Record.prototype._read = function() {
      this.frameInfo = this._io.readU2le();
      this.rigInfo = this._io.readU2le();
      switch (this.kind) {
      case Motn.RecordKind.KEYFRAMED:
        this.body = new KeyframedBody(this._io, this, this._root);
        break;
      case Motn.RecordKind.PROP:
        this.body = new PropBody(this._io, this, this._root);
        break;
      case Motn.RecordKind.SAMPLED:
        this.body = new SampledBody(this._io, this, this._root);
        break;
      }
    }

    /**
     * Block 2 holds u2 entries.
     */
    Object.defineProperty(Record.prototype, 'hasWideKeyCounts', {
      get: function() {
        if (this._m_hasWideKeyCounts !== undefined)
          return this._m_hasWideKeyCounts;
        this._m_hasWideKeyCounts = (this.frameInfo & 32768) != 0;
        return this._m_hasWideKeyCounts;
      }
    });

    /**
     * What the rest of the record holds.
     */
    Object.defineProperty(Record.prototype, 'kind', {
      get: function() {
        if (this._m_kind !== undefined)
          return this._m_kind;
        this._m_kind = (this.rigInfo == 65535 ? 2 : ((this.rigInfo & 32768) != 0 ? 1 : 0));
        return this._m_kind;
      }
    });

    /**
     * Number of frames; keys run from frame 0 to `num_frames - 1`.
     */
    Object.defineProperty(Record.prototype, 'numFrames', {
      get: function() {
        if (this._m_numFrames !== undefined)
          return this._m_numFrames;
        this._m_numFrames = this.frameInfo & 32767;
        return this._m_numFrames;
      }
    });

    /**
     * Rig (skeleton type) id; for a prop record this is 0x7fff.
     */
    Object.defineProperty(Record.prototype, 'rigId', {
      get: function() {
        if (this._m_rigId !== undefined)
          return this._m_rigId;
        this._m_rigId = this.rigInfo & 32767;
        return this._m_rigId;
      }
    });

    /**
     * Bits 0-14: the number of frames. Bit 15: block 2 holds u2 key
     * counts instead of u1 (a rule from ShenmueDK and DashGL; the retail
     * file never sets it).
     */

    /**
     * Bits 0-14: the rig (skeleton) id, 0 for the standard human rig.
     * Bit 15 set marks the non-keyframed kinds; 0xffff is a prop record.
     */

    /**
     * The kind-specific part, starting at record offset 0x04.
     */

    /**
     * Absolute offset of this record; block offsets are relative to it.
     */

    return Record;
  })();

  /**
   * A record sampled every frame (rig word 0x8000 | rig): a 10-byte header
   * after the rig word, then `num_frames` frames of `len_frame` bytes from
   * record offset 0x0E. The record is therefore exactly
   * `0x0E + num_frames * len_frame` bytes (9 of 9 in the retail file).
   * 
   * The header holds a 48-bit bone mask (`mask_bones_0_31`, then
   * `mask_bones_32_47`; bit n = bone n). A frame is the root position (3
   * binary16 words, metres), the root rotation (3 int16 angles, 0x10000 =
   * 360 degrees), then for every bone whose mask bit is set, in id order,
   * 3 int16 angles x, y, z, or 1 int16 angle for the hinge bones 7, 14, 28
   * and 34. This layout consumes every frame of the retail file exactly
   * (`check_len_frame`), and the angles of the standard-rig records equal
   * those of their keyframed `*_NEW_ST` counterparts (docs/SEMANTICS.md has
   * the figures). A hinge angle turns about the bone's z axis and a triple
   * composes as Rz * Ry * Rx (docs/SEMANTICS.md, "Rotations, axes and sides").
   * Not decided by the file: whether `unknown_0c` holds mask bits 48-63.
   */

  var SampledBody = Motn.SampledBody = (function() {
    function SampledBody(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    SampledBody.prototype._read = function() {
      this.lenFrame = this._io.readU2le();
      if (!(this.lenFrame >= 6)) {
        throw new KaitaiStream.ValidationLessThanError(6, this.lenFrame, this._io, "/types/sampled_body/seq/0");
      }
      this.maskBones031 = this._io.readU4le();
      this.maskBones3247 = this._io.readU2le();
      this.unknown0c = this._io.readU2le();
      if (this.lenFrame != 2 * this.numWords) {
        this.checkLenFrame = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkLenFrame, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkLenFrame, this._io, "/types/sampled_body/seq/4");
        }
      }
      this._raw_frames = [];
      this.frames = [];
      for (var i = 0; i < this._parent.numFrames; i++) {
        this._raw_frames.push(this._io.readBytes(this.lenFrame));
        var _io__raw_frames = new KaitaiStream(this._raw_frames[i]);
        this.frames.push(new SampledFrame(_io__raw_frames, this, this._root));
      }
    }

    /**
     * Running count of the words the mask selects, bone by bone.
     */
    Object.defineProperty(SampledBody.prototype, 'bonesWords', {
      get: function() {
        if (this._m_bonesWords !== undefined)
          return this._m_bonesWords;
        this._m_bonesWords = [];
        for (var i = 0; i < 48; i++) {
          this._m_bonesWords.push(new SampledMaskCount(this._io, this, this._root, i, (i == 0 ? 0 : this.bonesWords[i - 1].total)));
        }
        return this._m_bonesWords;
      }
    });

    /**
     * Words per frame the mask selects; `len_frame` must be twice this.
     */
    Object.defineProperty(SampledBody.prototype, 'numWords', {
      get: function() {
        if (this._m_numWords !== undefined)
          return this._m_numWords;
        this._m_numWords = 6 + this.bonesWords[this.bonesWords.length - 1].total;
        return this._m_numWords;
      }
    });

    /**
     * Bytes per frame (32 or 98 in the retail file): 2 bytes per word of
     * the layout the mask selects.
     */

    /**
     * Bones 0-31 present in each frame, bit n = bone n (0x80000000 = bone
     * 31 for the standard rig, 0xd62552a2 for rig 0xd in the retail file).
     */

    /**
     * Bones 32-47 present in each frame, bit n = bone 32 + n (21 = bones
     * 32, 34 and 36 in every sampled record of the retail file).
     */

    /**
     * 0 in every sampled record of the retail file; by its place possibly
     * the mask of bones 48-63, which the frame layout does not read.
     */

    /**
     * Never valid; present only when `len_frame` is not twice the number
     * of words the mask selects (`num_words`), so frames would not be
     * consumed exactly.
     */

    /**
     * One frame of `len_frame` bytes per frame, from record offset 0x0E.
     */

    return SampledBody;
  })();

  /**
   * One bone slot of a sampled frame.
   */

  var SampledBone = Motn.SampledBone = (function() {
    function SampledBone(_io, _parent, _root, boneId) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.boneId = boneId;

      this._read();
    }
    SampledBone.prototype._read = function() {
      if (this.mask.isPresent) {
        this.angles = [];
        for (var i = 0; i < (this.mask.isHinge ? 1 : 3); i++) {
          this.angles.push(this._io.readS2le());
        }
      }
    }

    /**
     * This bone's mask bit and hinge flag.
     */
    Object.defineProperty(SampledBone.prototype, 'mask', {
      get: function() {
        if (this._m_mask !== undefined)
          return this._m_mask;
        this._m_mask = this._parent._parent.bonesWords[this.boneId];
        return this._m_mask;
      }
    });

    /**
     * Angles x, y, z (int16, 0x10000 = 360 degrees); one angle for a
     * hinge bone (7, 14, 28, 34), a rotation about its z axis.
     */

    /**
     * Bone id, 0-47.
     */

    return SampledBone;
  })();

  /**
   * One frame of a sampled record: the root, then the masked bones in id
   * order. Each bone slot 0-47 is listed; a slot whose mask bit is clear
   * reads nothing.
   */

  var SampledFrame = Motn.SampledFrame = (function() {
    function SampledFrame(_io, _parent, _root) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;

      this._read();
    }
    SampledFrame.prototype._read = function() {
      this.rootPosition = [];
      for (var i = 0; i < 3; i++) {
        this.rootPosition.push(this._io.readU2le());
      }
      this.rootRotation = [];
      for (var i = 0; i < 3; i++) {
        this.rootRotation.push(this._io.readS2le());
      }
      this.bones = [];
      for (var i = 0; i < 48; i++) {
        this.bones.push(new SampledBone(this._io, this, this._root, i));
      }
    }

    /**
     * Root position x, y, z, binary16 metres (y is about 1.1, the hip
     * height, in the retail file).
     */

    /**
     * Root rotation x, y, z, int16 angles (0x10000 = 360 degrees).
     */

    /**
     * Bone slots 0-47; slot n holds bone n's angles if its mask bit is set.
     */

    return SampledFrame;
  })();

  /**
   * One step of the running word count of a sampled record's mask (reads no bytes).
   */

  var SampledMaskCount = Motn.SampledMaskCount = (function() {
    function SampledMaskCount(_io, _parent, _root, boneId, wordsBefore) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.boneId = boneId;
      this.wordsBefore = wordsBefore;

      this._read();
    }
    SampledMaskCount.prototype._read = function() {
    }

    /**
     * A hinge bone (one angle per frame).
     */
    Object.defineProperty(SampledMaskCount.prototype, 'isHinge', {
      get: function() {
        if (this._m_isHinge !== undefined)
          return this._m_isHinge;
        this._m_isHinge =  ((this.boneId == 7) || (this.boneId == 14) || (this.boneId == 28) || (this.boneId == 34)) ;
        return this._m_isHinge;
      }
    });

    /**
     * The mask bit of this bone is set.
     */
    Object.defineProperty(SampledMaskCount.prototype, 'isPresent', {
      get: function() {
        if (this._m_isPresent !== undefined)
          return this._m_isPresent;
        this._m_isPresent = (this.boneId < 32 ? this._parent.maskBones031 >>> this.boneId & 1 : this._parent.maskBones3247 >>> this.boneId - 32 & 1) != 0;
        return this._m_isPresent;
      }
    });

    /**
     * Words of the bones 0 .. bone_id.
     */
    Object.defineProperty(SampledMaskCount.prototype, 'total', {
      get: function() {
        if (this._m_total !== undefined)
          return this._m_total;
        this._m_total = this.wordsBefore + (this.isPresent ? (this.isHinge ? 1 : 3) : 0);
        return this._m_total;
      }
    });

    /**
     * Bone id, 0-47.
     */

    /**
     * Words the mask selects for the bones below this one.
     */

    return SampledMaskCount;
  })();

  /**
   * One track's 2-bit key codes (block 4), four per byte, first key in the top bits.
   */

  var TrackCodes = Motn.TrackCodes = (function() {
    function TrackCodes(_io, _parent, _root, iTrack) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.iTrack = iTrack;

      this._read();
    }
    TrackCodes.prototype._read = function() {
      this.packed = this._io.readBytes(Math.floor((this.numKeys + 3) / 4));
      if ((this.packed[this.packed.length - 1] & (1 << 2 * KaitaiStream.mod(4 - KaitaiStream.mod(this.numKeys, 4), 4)) - 1) != 0) {
        this.checkUnusedBits = this._io.readBytes(0);
        if (!((KaitaiStream.byteArrayCompare(this.checkUnusedBits, new Uint8Array([0])) == 0))) {
          throw new KaitaiStream.ValidationNotEqualError(new Uint8Array([0]), this.checkUnusedBits, this._io, "/types/track_codes/seq/1");
        }
      }
    }

    /**
     * Number of keys of the track.
     */
    Object.defineProperty(TrackCodes.prototype, 'numKeys', {
      get: function() {
        if (this._m_numKeys !== undefined)
          return this._m_numKeys;
        this._m_numKeys = this._parent.numInnerKeys[this.iTrack] + 2;
        return this._m_numKeys;
      }
    });

    /**
     * The packed codes; key j is `(packed[j / 4] >> (6 - 2 * (j % 4))) & 3`.
     */

    /**
     * Never valid; present only when a bit pair after the last key is set.
     */

    /**
     * Track number.
     */

    return TrackCodes;
  })();

  /**
   * One track's intermediate key frame numbers (block 3).
   */

  var TrackFrames = Motn.TrackFrames = (function() {
    function TrackFrames(_io, _parent, _root, iTrack) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.iTrack = iTrack;

      this._read();
    }
    TrackFrames.prototype._read = function() {
      this.inner = [];
      for (var i = 0; i < this._parent.numInnerKeys[this.iTrack]; i++) {
        switch ((this._parent.hasU2Frames ? 1 : 0)) {
        case 0:
          this.inner.push(this._io.readU1());
          break;
        case 1:
          this.inner.push(this._io.readU2le());
          break;
        }
        if (!(this.inner[i] <= this._parent._parent.numFrames - 1)) {
          throw new KaitaiStream.ValidationGreaterThanError(this._parent._parent.numFrames - 1, this.inner[i], this._io, "/types/track_frames/seq/0");
        }
      }
    }

    /**
     * Frames of keys 1 .. num_keys-2, non-decreasing; a repeated frame
     * is a step. Key 0 is at frame 0 and the last key at
     * `num_frames - 1`, implicitly.
     */

    /**
     * Track number.
     */

    return TrackFrames;
  })();

  /**
   * One track's keys, with their words from block 5.
   */

  var TrackKeys = Motn.TrackKeys = (function() {
    function TrackKeys(_io, _parent, _root, iTrack) {
      this._io = _io;
      this._parent = _parent;
      this._root = _root;
      this.iTrack = iTrack;

      this._read();
    }
    TrackKeys.prototype._read = function() {
      this.keys = [];
      for (var i = 0; i < this._parent.numInnerKeys[this.iTrack] + 2; i++) {
        this.keys.push(new Key(this._io, this, this._root, this.iTrack, i));
      }
    }

    /**
     * The keys in frame order.
     */

    /**
     * Track number.
     */

    return TrackKeys;
  })();

  /**
   * The data section walked record by record: the records tile it with no
   * gap, so unreferenced ("orphan") records are found too. The 32-byte
   * build stamp follows.
   */
  Object.defineProperty(Motn.prototype, 'dataSection', {
    get: function() {
      if (this._m_dataSection !== undefined)
        return this._m_dataSection;
      var _pos = this._io.pos;
      this._io.seek(this.header.ofsData);
      this._m_dataSection = new DataSection(this._io, this, this._root);
      this._io.seek(_pos);
      return this._m_dataSection;
    }
  });

  /**
   * The sequence table, one 8-byte entry per named sequence.
   */
  Object.defineProperty(Motn.prototype, 'entries', {
    get: function() {
      if (this._m_entries !== undefined)
        return this._m_entries;
      var _pos = this._io.pos;
      this._io.seek(this.header.ofsSequenceTable);
      this._m_entries = [];
      for (var i = 0; i < this.header.numEntries; i++) {
        this._m_entries.push(new Entry(this._io, this, this._root, i));
      }
      this._io.seek(_pos);
      return this._m_entries;
    }
  });

  /**
   * The extra-data region walked block by block: the blocks tile it with
   * no gap, so this finds every block whether or not an entry names it.
   */
  Object.defineProperty(Motn.prototype, 'extraData', {
    get: function() {
      if (this._m_extraData !== undefined)
        return this._m_extraData;
      var _pos = this._io.pos;
      this._io.seek(this.ofsExtraRegion);
      this._m_extraData = new ExtraRegion(this._io, this, this._root);
      this._io.seek(_pos);
      return this._m_extraData;
    }
  });

  /**
   * Length of the build stamp at the end of the file.
   */
  Object.defineProperty(Motn.prototype, 'lenTrailer', {
    get: function() {
      if (this._m_lenTrailer !== undefined)
        return this._m_lenTrailer;
      this._m_lenTrailer = 32;
      return this._m_lenTrailer;
    }
  });

  /**
   * The names, back to back after the pointer table, and the padding up to the data section.
   */
  Object.defineProperty(Motn.prototype, 'nameStrings', {
    get: function() {
      if (this._m_nameStrings !== undefined)
        return this._m_nameStrings;
      var _pos = this._io.pos;
      this._io.seek(this.header.ofsNameTable + 4 * this.header.numEntries);
      this._m_nameStrings = new NameStrings(this._io, this, this._root);
      this._io.seek(_pos);
      return this._m_nameStrings;
    }
  });

  /**
   * Absolute offset of the extra-data region, right after the sequence
   * table; the region ends at the name table.
   */
  Object.defineProperty(Motn.prototype, 'ofsExtraRegion', {
    get: function() {
      if (this._m_ofsExtraRegion !== undefined)
        return this._m_ofsExtraRegion;
      this._m_ofsExtraRegion = this.header.ofsSequenceTable + 8 * this.header.numEntries;
      return this._m_ofsExtraRegion;
    }
  });

  /**
   * The name pointer table: one absolute offset per entry, in table order.
   * The NUL-terminated names follow it directly, back to back.
   */
  Object.defineProperty(Motn.prototype, 'ofsNames', {
    get: function() {
      if (this._m_ofsNames !== undefined)
        return this._m_ofsNames;
      var _pos = this._io.pos;
      this._io.seek(this.header.ofsNameTable);
      this._m_ofsNames = [];
      for (var i = 0; i < this.header.numEntries; i++) {
        this._m_ofsNames.push(this._io.readU4le());
      }
      this._io.seek(_pos);
      return this._m_ofsNames;
    }
  });

  /**
   * The 32-byte file header at offset 0.
   */

  return Motn;
})();
Motn_.Motn = Motn;
});
