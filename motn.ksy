meta:
  id: motn
  title: Shenmue MOTN motion data (motion.bin)
  application: Shenmue (Sega Dreamcast, 1999)
  file-extension: bin
  xref:
    wiki: https://wulinshu.raymonf.me/index.php/MOTN
  tags:
    - animation
    - game
  license: CC0-1.0
  ks-version: '0.11'
  endian: le
doc: |
  MOTN is the skeletal animation container of Shenmue. The game keeps all of
  its character motions in one file, `motion.bin` (1,826,800 bytes in the
  retail game), and the same layout appears as MOTN chunks in its archives.

  A file has five regions, in this order:

  1. a 32-byte `header` holding the absolute offsets of the regions, the
     entry count (in the low 12 bits of `attributes`, plus one; no
     terminating entry is stored) and the file length;
  2. the sequence table (`entries`): per entry an offset of its record
     relative to the data section and an absolute offset of its extra-data
     block;
  3. the extra-data blocks (a 12-byte header, fixed-size commands, then
     events such as footsteps; not needed to decode keyframes), back to
     back up to the name table;
  4. the name table: one u4 absolute pointer per entry, then the
     NUL-terminated ASCII names back to back;
  5. the data section: the records, tiled with no gaps and only 2-byte
     aligned, followed by a 32-byte build stamp (`data_section.trailer`).

  Both tiled regions can be walked without the table: `extra_data` and
  `data_section` parse each structure where the previous one ends, which
  also finds the records no entry references (7 "orphans" in the retail
  file). Together with the header, the tables, the names and the two
  paddings (`file_header.reserved`, `name_strings.padding`), every byte of
  the retail file belongs to a field of this spec.

  Several entries may share one record (mirrored `_L`/`_R` names and
  aliases): the retail file has 1,559 entries and 1,319 distinct records.

  A record starts with the frame count and a rig word. When bit 15 of the
  rig word is clear the record is **keyframed**, the common kind (1,293 of
  the retail file's referenced records), made of five blocks:

  - block 1, at 0x0C: one u2 per animated bone, `bone_id << 9` plus six
    channel bits (pos x/y/z = 0x100/0x80/0x40, rot x/y/z = 0x20/0x10/0x08),
    ended by a 0 word. Every set bit is one *track*; tracks are numbered
    in this order (bone by bone, then px, py, pz, rx, ry, rz).
  - block 2: per track the number of intermediate keys (u1, or u2 when bit
    15 of the frame word is set). Each track also has an implicit first key
    at frame 0 and an implicit last key at frame `num_frames - 1`.
  - block 3: per track the frame numbers of its intermediate keys (u1, or
    u2 after a 2-byte alignment when `num_frames > 255`).
  - block 4: per track, two bits per key packed most significant first,
    `ceil(num_keys / 4)` bytes, then one zero byte if needed to align
    block 5 to 2 bytes.
  - block 5: per track, per key, as many u2 words as the key's 2-bit code:
    0 = no data, 1 = [value], 2 = [slope, value], 3 = [slope_in,
    slope_out, value]. The words are IEEE binary16 floats: positions in
    metres, rotations in revolutions (1.0 = 360 degrees), slopes in units
    per second at 30 frames per second.

  The other two record kinds (bit 15 of the rig word set) are per-frame
  sampled skeletons (0x8000 | rig) and prop/object animations (0xffff).

  Every figure in these docs was checked against the retail file; the
  project's docs/FORMAT.md lists the command behind each one.
doc-ref:
  - https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md DashGL Tool-ShenmueMotn, README (the block layout)
  - https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp ShenmueDK, motn.cpp (reader)
  - https://github.com/Shenmue-Mods/ShenmueDKPy/blob/ad8943a5eb613d7632e314443afa5022d0e2d213/files/animation/motn.py ShenmueDKPy, motn.py (reader)
  - https://github.com/Shenmue-Mods/Knowledgebase/blob/ad31eeb8c09aee4c7187679ea6706c909ba8f2e8/Whats_Shenmue/MOTION_BIN_File_Structure.md Shenmue-Mods Knowledgebase, MOTION.BIN file structure
  - https://www.shenmuedojo.com/forum/index.php?threads/shenmue-animation-debug-thread.3054/
seq:
  - id: header
    type: file_header
    doc: The 32-byte file header at offset 0.
instances:
  entries:
    pos: header.ofs_sequence_table
    type: entry(_index)
    repeat: expr
    repeat-expr: header.num_entries
    doc: The sequence table, one 8-byte entry per named sequence.
  ofs_names:
    pos: header.ofs_name_table
    type: u4
    repeat: expr
    repeat-expr: header.num_entries
    doc: |
      The name pointer table: one absolute offset per entry, in table order.
      The NUL-terminated names follow it directly, back to back.
  ofs_extra_region:
    value: header.ofs_sequence_table + 8 * header.num_entries
    doc: |
      Absolute offset of the extra-data region, right after the sequence
      table; the region ends at the name table.
  extra_data:
    pos: ofs_extra_region
    type: extra_region
    doc: |
      The extra-data region walked block by block: the blocks tile it with
      no gap, so this finds every block whether or not an entry names it.
  name_strings:
    pos: header.ofs_name_table + 4 * header.num_entries
    type: name_strings
    doc: The names, back to back after the pointer table, and the padding up to the data section.
  data_section:
    pos: header.ofs_data
    type: data_section
    doc: |
      The data section walked record by record: the records tile it with no
      gap, so unreferenced ("orphan") records are found too. The 32-byte
      build stamp follows.
  len_trailer:
    value: 32
    doc: Length of the build stamp at the end of the file.
types:
  file_header:
    doc: File header; all offsets are absolute.
    seq:
      - id: ofs_sequence_table
        type: u4
        valid:
          min: 0x20
          max: _root._io.size
        doc: Absolute offset of the sequence table; 0x20 (right after this header) in the retail file.
      - id: ofs_name_table
        type: u4
        valid:
          min: ofs_sequence_table
          max: _root._io.size
        doc: Absolute offset of the name pointer table.
      - id: ofs_data
        type: u4
        valid:
          min: ofs_name_table
          max: _root._io.size
        doc: |
          Absolute offset of the data section; the sequence table's record
          offsets are relative to it.
      - id: attributes
        type: u4
        doc: |
          The entry count plus one in bits 0-11 (0x618 = 1,559 entries in the
          retail file). No terminating entry is stored for the "plus one".
          The bits above are kept as `attributes_high` (0 in the retail file).
      - id: check_num_entries
        size: 0
        if: (attributes & 0xfff) == 0
        valid:
          eq: '[0]'
        doc: |
          Never valid: present only when the low 12 bits of `attributes` are
          0, which would mean -1 entries. (Checks in this spec take this form,
          an `if` on the violation and a `valid` no empty read can meet,
          because the compiler's Nim target does not implement `valid: expr`.)
      - id: len_file
        type: u4
        valid: _root._io.size
        doc: Length of the whole file in bytes.
      - id: reserved
        size: 12
        doc: |
          Header padding: 12 zero bytes up to 0x20, where the sequence table
          starts in the retail file.
    instances:
      num_entries:
        value: (attributes & 0xfff) - 1
        doc: Number of entries in the sequence and name tables.
      attributes_high:
        value: attributes >> 12
        doc: Bits 12-31 of `attributes`; their meaning is unknown.
  entry:
    doc: |
      One sequence table entry: a named motion. Entries may share a record
      (several entries with the same `ofs_record_rel`).
    doc-ref: https://github.com/Shenmue-Mods/Knowledgebase/blob/ad31eeb8c09aee4c7187679ea6706c909ba8f2e8/Whats_Shenmue/MOTION_BIN_File_Structure.md Shenmue-Mods Knowledgebase, MOTION.BIN file structure
    -webide-representation: '{name}'
    params:
      - id: index
        type: u4
        doc: Position of this entry in the table.
    seq:
      - id: ofs_record_rel
        -orig-id: dataOff
        type: u4
        doc: Offset of the record, relative to the data section (`header.ofs_data`).
      - id: ofs_extra
        -orig-id: extraOff
        type: u4
        doc: |
          Absolute offset of this entry's extra-data block (commands and
          events), inside the region between the sequence table and the name
          table. Unlike `ofs_record_rel`, this one is not relative.
    instances:
      ofs_record:
        value: _root.header.ofs_data + ofs_record_rel
        doc: Absolute offset of the record.
      name:
        io: _root._io
        pos: _root.ofs_names[index]
        type: strz
        encoding: ASCII
        doc: The sequence name, e.g. `A_WALK_L_02`.
      record:
        io: _root._io
        pos: ofs_record
        type: record(ofs_record)
        doc: The motion record this entry names.
      extra:
        io: _root._io
        pos: ofs_extra
        type: extra_block(ofs_extra)
        doc: This entry's extra-data block (possibly shared with other entries).
  record:
    doc: |
      One motion record. The first two words are common to all kinds; the
      rest depends on `kind`.
    doc-ref:
      - https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md DashGL Tool-ShenmueMotn, README (the block layout)
      - https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp ShenmueDK, motn.cpp (reader)
    params:
      - id: ofs_record
        type: u4
        doc: Absolute offset of this record; block offsets are relative to it.
    seq:
      - id: frame_info
        -orig-id: fc
        type: u2
        doc: |
          Bits 0-14: the number of frames. Bit 15: block 2 holds u2 key
          counts instead of u1 (a rule from ShenmueDK and DashGL; the retail
          file never sets it).
      - id: rig_info
        type: u2
        doc: |
          Bits 0-14: the rig (skeleton) id, 0 for the standard human rig.
          Bit 15 set marks the non-keyframed kinds; 0xffff is a prop record.
      - id: body
        type:
          switch-on: kind
          cases:
            'record_kind::keyframed': keyframed_body
            'record_kind::sampled': sampled_body
            'record_kind::prop': prop_body
        doc: The kind-specific part, starting at record offset 0x04.
    instances:
      num_frames:
        value: frame_info & 0x7fff
        doc: Number of frames; keys run from frame 0 to `num_frames - 1`.
      has_wide_key_counts:
        value: (frame_info & 0x8000) != 0
        doc: Block 2 holds u2 entries.
      rig_id:
        value: rig_info & 0x7fff
        doc: Rig (skeleton type) id; for a prop record this is 0x7fff.
      kind:
        value: 'rig_info == 0xffff ? 2 : ((rig_info & 0x8000) != 0 ? 1 : 0)'
        enum: record_kind
        doc: What the rest of the record holds.
  keyframed_body:
    doc: |
      Blocks 1-5 of a keyframed record. Each block must end where the next
      one is declared to start (after its alignment byte, if any); a record
      where they do not is rejected at the `*_end` check that fails.
    doc-ref:
      - https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md DashGL Tool-ShenmueMotn, README (the block layout)
      - https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp ShenmueDK, motn.cpp (reader)
    seq:
      - id: ofs_block2
        type: u2
        valid:
          min: 14
        doc: Offset of block 2 (key counts), relative to the record.
      - id: ofs_block3
        type: u2
        valid:
          min: ofs_block2
        doc: Offset of block 3 (intermediate key frame numbers), relative to the record.
      - id: ofs_block4
        type: u2
        valid:
          min: ofs_block3
        doc: Offset of block 4 (key codes), relative to the record.
      - id: ofs_block5
        type: u2
        valid:
          min: ofs_block4
        doc: Offset of block 5 (key words), relative to the record.
      - id: block1
        size: ofs_block2 - 12
        type: channel_list
        doc: Block 1, the animated channels of each bone, up to its 0 terminator.
      - id: num_inner_keys
        type:
          switch-on: _parent.frame_info >> 15
          cases:
            0: u1
            1: u2
        repeat: expr
        repeat-expr: num_tracks
        doc: |
          Block 2: per track, the number of intermediate keys. The track has
          `num_inner_keys + 2` keys in all.
      - id: pad_block3
        type: u1
        if: has_u2_frames and (_io.pos - _parent.ofs_record) % 2 != 0
        valid: 0
        doc: Alignment byte before u2 frame numbers.
      - id: check_block2_end
        size: 0
        if: _io.pos != _parent.ofs_record + ofs_block3
        valid:
          eq: '[0]'
        doc: Never valid; present only when block 2 does not end exactly at `ofs_block3`.
      - id: frames
        type: track_frames(_index)
        repeat: expr
        repeat-expr: num_tracks
        doc: Block 3, per track.
      - id: check_block3_end
        size: 0
        if: _io.pos != _parent.ofs_record + ofs_block4
        valid:
          eq: '[0]'
        doc: Never valid; present only when block 3 does not end exactly at `ofs_block4`.
      - id: codes
        type: track_codes(_index)
        repeat: expr
        repeat-expr: num_tracks
        doc: Block 4, per track.
      - id: pad_block5
        type: u1
        if: (_io.pos - _parent.ofs_record) % 2 != 0
        valid: 0
        doc: Alignment byte before block 5.
      - id: check_block4_end
        size: 0
        if: _io.pos != _parent.ofs_record + ofs_block5
        valid:
          eq: '[0]'
        doc: Never valid; present only when block 4 (and its alignment byte) does not end exactly at `ofs_block5`.
      - id: keys
        type: track_keys(_index)
        repeat: expr
        repeat-expr: num_tracks
        doc: Block 5, per track. It ends where the next record starts.
    instances:
      num_tracks:
        value: block1.channel_sets.last.ofs_track_end
        doc: Number of tracks (set channel bits in block 1).
      has_u2_frames:
        value: _parent.num_frames > 255
        doc: Block 3 holds u2 frame numbers.
  channel_list:
    doc: Block 1, exactly `ofs_block2 - 12` bytes.
    seq:
      - id: channel_sets
        type: 'channel_set(_index == 0 ? 0 : channel_sets[_index - 1].ofs_track_end)'
        repeat: until
        repeat-until: _.is_terminator
        doc: One word per bone; the last is the 0 terminator.
      - id: check_block1_end
        size: 0
        if: not _io.eof
        valid:
          eq: '[0]'
        doc: Never valid; present only when words follow the terminator before `ofs_block2`.
    instances:
      num_bones:
        value: channel_sets.size - 1
        doc: Number of animated bones (the terminator excluded).
  channel_set:
    doc: One block-1 word, the channels animated on one bone.
    params:
      - id: ofs_track
        type: u4
        doc: Number of the first track of this bone (tracks of earlier bones come first).
    seq:
      - id: raw
        type: u2
        doc: |
          `bone_id << 9 | channel bits`. Bits 0-2 are 0 in every record
          (ShenmueDKPy calls them scale x/y/z; no record uses them).
      - id: check_reserved_bits
        size: 0
        if: (raw & 0x7) != 0
        valid:
          eq: '[0]'
        doc: |
          Never valid; present only when bits 0-2 are set. What such
          channels would store is unknown, so they are rejected rather than
          misread.
    instances:
      is_terminator:
        value: raw == 0
        doc: The 0 word ends block 1.
      bone_id:
        value: raw >> 9
        doc: Bone (node) id, 0-127; ids ascend within a record.
      has_pos_x:
        value: (raw & 0x100) != 0
        doc: Channel bit 0x100.
      has_pos_y:
        value: (raw & 0x80) != 0
        doc: Channel bit 0x80.
      has_pos_z:
        value: (raw & 0x40) != 0
        doc: Channel bit 0x40.
      has_rot_x:
        value: (raw & 0x20) != 0
        doc: Channel bit 0x20.
      has_rot_y:
        value: (raw & 0x10) != 0
        doc: Channel bit 0x10.
      has_rot_z:
        value: (raw & 0x08) != 0
        doc: Channel bit 0x08.
      num_upto_pos_x:
        value: (raw >> 8) & 1
        doc: Set channel bits up to and including pos x.
      num_upto_pos_y:
        value: num_upto_pos_x + ((raw >> 7) & 1)
        doc: Set channel bits up to and including pos y.
      num_upto_pos_z:
        value: num_upto_pos_y + ((raw >> 6) & 1)
        doc: Set channel bits up to and including pos z.
      num_upto_rot_x:
        value: num_upto_pos_z + ((raw >> 5) & 1)
        doc: Set channel bits up to and including rot x.
      num_upto_rot_y:
        value: num_upto_rot_x + ((raw >> 4) & 1)
        doc: Set channel bits up to and including rot y.
      num_channels:
        value: num_upto_rot_y + ((raw >> 3) & 1)
        doc: Number of channels (tracks) of this bone.
      ofs_track_end:
        value: ofs_track + num_channels
        doc: Number of the first track after this bone.
      channels:
        type: channel(_index)
        repeat: expr
        repeat-expr: num_channels
        doc: The tracks of this bone, in file order.
  channel:
    doc: |
      One track: a bone's channel and axis, with its keys gathered from
      blocks 2-5. Reads no bytes itself.
    -webide-representation: 'bone {bone_id:dec} {channel} {axis}'
    params:
      - id: i_channel
        type: u1
        doc: Position among the bone's channels.
    instances:
      slot:
        value: >-
          i_channel < _parent.num_upto_pos_x ? 0 :
          i_channel < _parent.num_upto_pos_y ? 1 :
          i_channel < _parent.num_upto_pos_z ? 2 :
          i_channel < _parent.num_upto_rot_x ? 3 :
          i_channel < _parent.num_upto_rot_y ? 4 : 5
        doc: Which channel bit this is, 0 = pos x ... 5 = rot z.
      channel:
        value: 'slot < 3 ? 0 : 1'
        enum: channel_kind
        doc: Position or rotation.
      axis:
        value: slot % 3
        enum: axis
        doc: The axis.
      bone_id:
        value: _parent.bone_id
        doc: The bone this track animates.
      i_track:
        value: _parent.ofs_track + i_channel
        doc: Track number within the record (index into blocks 2-5).
      num_keys:
        value: _parent._parent._parent.num_inner_keys[i_track] + 2
        doc: Number of keys, the implicit first and last included.
      frames:
        value: _parent._parent._parent.frames[i_track]
        doc: This track's block-3 entry.
      codes:
        value: _parent._parent._parent.codes[i_track]
        doc: This track's block-4 entry.
      keys:
        value: _parent._parent._parent.keys[i_track].keys
        doc: This track's keys with their block-5 words.
  track_frames:
    doc: One track's intermediate key frame numbers (block 3).
    params:
      - id: i_track
        type: u4
        doc: Track number.
    seq:
      - id: inner
        type:
          switch-on: '_parent.has_u2_frames ? 1 : 0'
          cases:
            0: u1
            1: u2
        repeat: expr
        repeat-expr: _parent.num_inner_keys[i_track]
        valid:
          max: _parent._parent.num_frames - 1
        doc: |
          Frames of keys 1 .. num_keys-2, non-decreasing; a repeated frame
          is a step. Key 0 is at frame 0 and the last key at
          `num_frames - 1`, implicitly.
  track_codes:
    doc: One track's 2-bit key codes (block 4), four per byte, first key in the top bits.
    params:
      - id: i_track
        type: u4
        doc: Track number.
    seq:
      - id: packed
        size: (num_keys + 3) / 4
        doc: The packed codes; key j is `(packed[j / 4] >> (6 - 2 * (j % 4))) & 3`.
      - id: check_unused_bits
        size: 0
        if: (packed[packed.length - 1] & ((1 << (2 * ((4 - num_keys % 4) % 4))) - 1)) != 0
        valid:
          eq: '[0]'
        doc: Never valid; present only when a bit pair after the last key is set.
    instances:
      num_keys:
        value: _parent.num_inner_keys[i_track] + 2
        doc: Number of keys of the track.
  track_keys:
    doc: One track's keys, with their words from block 5.
    params:
      - id: i_track
        type: u4
        doc: Track number.
    seq:
      - id: keys
        type: key(i_track, _index)
        repeat: expr
        repeat-expr: _parent.num_inner_keys[i_track] + 2
        doc: The keys in frame order.
  key:
    doc: One key of one track.
    doc-ref:
      - https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md DashGL Tool-ShenmueMotn, README (the block layout)
      - https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp ShenmueDK, motn.cpp (reader)
    -webide-representation: 'frame {frame:dec} code {code:dec}'
    params:
      - id: i_track
        type: u4
        doc: Track number.
      - id: i_key
        type: u4
        doc: Key number within the track.
    seq:
      - id: words
        type: u2
        repeat: expr
        repeat-expr: code
        doc: |
          The key's binary16 words: the value is always the last word; with
          code 3 the first two are the in and out slopes, with code 2 the
          first is the slope on both sides.
    instances:
      code:
        value: (_parent._parent.codes[i_track].packed[i_key / 4] >> (6 - 2 * (i_key % 4))) & 3
        doc: The 2-bit code from block 4, which is also the number of words.
      interpolation:
        value: code
        enum: key_code
        doc: The code as a name.
      frame:
        value: >-
          i_key == 0 ? 0 :
          i_key == _parent._parent.num_inner_keys[i_track] + 1 ? _parent._parent._parent.num_frames - 1 :
          _parent._parent.frames[i_track].inner[i_key - 1]
        doc: The frame of this key.
      value_word:
        value: words[code - 1]
        if: code != 0
        doc: The value, binary16 bits.
      slope_in_word:
        value: words[0]
        if: code >= 2
        doc: Incoming slope per second, binary16 bits.
      slope_out_word:
        value: words[code - 2]
        if: code >= 2
        doc: Outgoing slope per second, binary16 bits.
  sampled_body:
    doc: |
      A record sampled every frame (rig word 0x8000 | rig): a 10-byte header
      after the rig word, then `num_frames` frames of `len_frame` bytes from
      record offset 0x0E. The record is therefore exactly
      `0x0E + num_frames * len_frame` bytes (9 of 9 in the retail file).

      The header holds a 48-bit bone mask (`mask_bones_0_31`, then
      `mask_bones_32_47`; bit n = bone n). A frame is the root position (3
      binary16 words, metres), the root rotation (3 int16 angles, 0x10000 =
      360 degrees), then for every bone whose mask bit is set, in id order,
      3 int16 angles x, y, z, or 1 int16 angle for the hinge bones 7, 14, 28
      and 34. This layout consumes every frame of the retail file exactly
      (`check_len_frame`), and the angles of the standard-rig records equal
      those of their keyframed `*_NEW_ST` counterparts (docs/SEMANTICS.md has
      the figures). A hinge angle turns about the bone's z axis and a triple
      composes as Rz * Ry * Rx (docs/SEMANTICS.md, "Rotations, axes and sides").
      Not decided by the file: whether `unknown_0c` holds mask bits 48-63.
    seq:
      - id: len_frame
        -orig-id: stride
        type: u2
        valid:
          min: 6
        doc: |
          Bytes per frame (32 or 98 in the retail file): 2 bytes per word of
          the layout the mask selects.
      - id: mask_bones_0_31
        type: u4
        doc: |
          Bones 0-31 present in each frame, bit n = bone n (0x80000000 = bone
          31 for the standard rig, 0xd62552a2 for rig 0xd in the retail file).
      - id: mask_bones_32_47
        type: u2
        doc: |
          Bones 32-47 present in each frame, bit n = bone 32 + n (21 = bones
          32, 34 and 36 in every sampled record of the retail file).
      - id: unknown_0c
        type: u2
        doc: |
          0 in every sampled record of the retail file; by its place possibly
          the mask of bones 48-63, which the frame layout does not read.
      - id: check_len_frame
        size: 0
        if: len_frame != 2 * num_words
        valid:
          eq: '[0]'
        doc: |
          Never valid; present only when `len_frame` is not twice the number
          of words the mask selects (`num_words`), so frames would not be
          consumed exactly.
      - id: frames
        size: len_frame
        type: sampled_frame
        repeat: expr
        repeat-expr: _parent.num_frames
        doc: One frame of `len_frame` bytes per frame, from record offset 0x0E.
    instances:
      num_words:
        value: 6 + bones_words.last.total
        doc: Words per frame the mask selects; `len_frame` must be twice this.
      bones_words:
        type: 'sampled_mask_count(_index, _index == 0 ? 0 : bones_words[_index - 1].total)'
        repeat: expr
        repeat-expr: 48
        doc: Running count of the words the mask selects, bone by bone.
  sampled_mask_count:
    doc: One step of the running word count of a sampled record's mask (reads no bytes).
    params:
      - id: bone_id
        type: u1
        doc: Bone id, 0-47.
      - id: words_before
        type: u2
        doc: Words the mask selects for the bones below this one.
    instances:
      is_present:
        value: >-
          (bone_id < 32 ? (_parent.mask_bones_0_31 >> bone_id) & 1
          : (_parent.mask_bones_32_47 >> (bone_id - 32)) & 1) != 0
        doc: The mask bit of this bone is set.
      is_hinge:
        value: bone_id == 7 or bone_id == 14 or bone_id == 28 or bone_id == 34
        doc: A hinge bone (one angle per frame).
      total:
        value: 'words_before + (is_present ? (is_hinge ? 1 : 3) : 0)'
        doc: Words of the bones 0 .. bone_id.
  sampled_frame:
    doc: |
      One frame of a sampled record: the root, then the masked bones in id
      order. Each bone slot 0-47 is listed; a slot whose mask bit is clear
      reads nothing.
    seq:
      - id: root_position
        type: u2
        repeat: expr
        repeat-expr: 3
        doc: |
          Root position x, y, z, binary16 metres (y is about 1.1, the hip
          height, in the retail file).
      - id: root_rotation
        type: s2
        repeat: expr
        repeat-expr: 3
        doc: Root rotation x, y, z, int16 angles (0x10000 = 360 degrees).
      - id: bones
        type: sampled_bone(_index)
        repeat: expr
        repeat-expr: 48
        doc: Bone slots 0-47; slot n holds bone n's angles if its mask bit is set.
  sampled_bone:
    doc: One bone slot of a sampled frame.
    params:
      - id: bone_id
        type: u1
        doc: Bone id, 0-47.
    seq:
      - id: angles
        type: s2
        repeat: expr
        repeat-expr: 'mask.is_hinge ? 1 : 3'
        if: mask.is_present
        doc: |
          Angles x, y, z (int16, 0x10000 = 360 degrees); one angle for a
          hinge bone (7, 14, 28, 34), a rotation about its z axis.
    instances:
      mask:
        value: _parent._parent.bones_words[bone_id]
        doc: This bone's mask bit and hinge flag.
  prop_body:
    doc: |
      A prop/object record (rig word 0xffff): an 8-byte header after the
      rig word, `num_nodes` node records of 32 bytes, then each node's
      arrays in node order (its scale array, then its x, y, z angle
      arrays). Every array has `num_frames + 1` samples. The record is
      therefore exactly `12 + 32 * num_nodes + sum over nodes of
      (scale array ? 6 : 0) * (num_frames + 1) + (number of angle arrays)
      * 2 * (num_frames + 1)` bytes (17 of 17 in the retail file); each
      array must start at the offset its node names (`check_*` fields).
    seq:
      - id: unknown_04
        type: u2
        doc: 0x3c00 (binary16 1.0) in every prop record of the retail file; meaning unknown.
      - id: unknown_06
        type: u2
        doc: 0 in every prop record of the retail file.
      - id: num_nodes
        type: u2
        doc: Number of 32-byte node records that follow the header.
      - id: unknown_0a
        type: u2
        doc: 0 in every prop record of the retail file.
      - id: nodes
        type: prop_node
        repeat: expr
        repeat-expr: num_nodes
        doc: The node records, from record offset 0x0C.
      - id: arrays
        type: prop_node_arrays(_index)
        repeat: expr
        repeat-expr: num_nodes
        doc: The per-frame arrays of each node, in node order.
    instances:
      num_samples:
        value: _parent.num_frames + 1
        doc: Samples per array (frames 0 .. num_frames).
  prop_node:
    doc: One 32-byte node record of a prop record.
    seq:
      - id: ofs_scales
        type: u2
        doc: |
          Offset (relative to the record) of this node's per-frame scale
          array, `num_frames + 1` samples of x, y, z binary16 scales, or 0
          if the node has none.
      - id: scale
        type: u2
        repeat: expr
        repeat-expr: 3
        doc: Constant scale x, y, z (binary16; 1.0 in the retail file).
      - id: rotation
        type: prop_angle_axis
        repeat: expr
        repeat-expr: 3
        doc: Rotation about x, y, z.
      - id: position
        type: prop_position_axis
        repeat: expr
        repeat-expr: 3
        doc: Position x, y, z.
  prop_angle_axis:
    doc: One rotation axis of a prop node.
    seq:
      - id: ofs_angles
        type: u2
        doc: |
          Offset (relative to the record) of the per-frame int16 angle
          array (0x10000 = 360 degrees), or 0 if the axis has none.
      - id: angle
        type: s2
        doc: Constant angle, 0x10000 = 360 degrees (0x8000 = 180 degrees).
  prop_position_axis:
    doc: One position axis of a prop node.
    seq:
      - id: ofs_positions
        type: u2
        doc: |
          0 in every node of the retail file; by its place, the offset of a
          per-frame position array. Such arrays are not known, so a
          non-zero value is rejected (`prop_node_arrays.check_position_array`).
      - id: position
        type: u2
        doc: Constant position, binary16 metres.
  prop_node_arrays:
    doc: The arrays of one prop node, in file order.
    params:
      - id: i_node
        type: u4
        doc: Node number.
    seq:
      - id: check_position_array
        size: 0
        if: >-
          node.position[0].ofs_positions != 0 or node.position[1].ofs_positions != 0
          or node.position[2].ofs_positions != 0
        valid:
          eq: '[0]'
        doc: |
          Never valid; present only when a position array offset is non-zero,
          which no record of the retail file has, so the array's layout is unknown.
      - id: check_scales_start
        size: 0
        if: node.ofs_scales != 0 and _io.pos != _parent._parent.ofs_record + node.ofs_scales
        valid:
          eq: '[0]'
        doc: Never valid; present only when the scale array does not start at `ofs_scales`.
      - id: scales
        type: u2
        repeat: expr
        repeat-expr: 3 * _parent.num_samples
        if: node.ofs_scales != 0
        doc: Per frame, scale x, y, z (binary16).
      - id: angles
        type: prop_angle_array(i_node, _index)
        repeat: expr
        repeat-expr: 3
        doc: The angle arrays of axes x, y, z (empty where the node has none).
    instances:
      node:
        value: _parent.nodes[i_node]
        doc: The node record these arrays belong to.
  prop_angle_array:
    doc: One axis's per-frame angles.
    params:
      - id: i_node
        type: u4
        doc: Node number.
      - id: i_axis
        type: u1
        doc: Axis, 0 = x, 1 = y, 2 = z.
    seq:
      - id: check_start
        size: 0
        if: ofs_angles != 0 and _io.pos != _parent._parent._parent.ofs_record + ofs_angles
        valid:
          eq: '[0]'
        doc: Never valid; present only when the angle array does not start at its node's `ofs_angles`.
      - id: samples
        type: s2
        repeat: expr
        repeat-expr: _parent._parent.num_samples
        if: ofs_angles != 0
        doc: Angle per frame, 0x10000 = 360 degrees.
    instances:
      ofs_angles:
        value: _parent._parent.nodes[i_node].rotation[i_axis].ofs_angles
        doc: Where the node says this array starts.
  data_section:
    doc: |
      The data section: records back to back (2-byte aligned, no padding
      between them) up to the build stamp.
    seq:
      - id: records
        type: record(_io.pos)
        repeat: until
        repeat-until: _io.pos >= _root._io.size - _root.len_trailer
        doc: Every record in file order, referenced or not.
      - id: check_data_end
        size: 0
        if: _io.pos != _root._io.size - _root.len_trailer
        valid:
          eq: '[0]'
        doc: Never valid; present only when the last record does not end exactly at the build stamp.
      - id: trailer
        type: build_stamp
        doc: The 32-byte build stamp.
  build_stamp:
    doc: |
      The last 32 bytes of the file: a ctime-style build date, e.g.
      "Fri Nov 12 16:10:23 1999" and a newline, padded with NULs.
    seq:
      - id: text
        size: 32
        type: strz
        encoding: ASCII
        doc: The stamp text up to its first NUL.
  name_strings:
    doc: The NUL-terminated names after the pointer table, and the padding after them.
    seq:
      - id: names
        type: strz
        encoding: ASCII
        repeat: expr
        repeat-expr: _root.header.num_entries
        doc: The names in pointer-table order (the strings are contiguous).
      - id: check_names_end
        size: 0
        if: _io.pos > _root.header.ofs_data
        valid:
          eq: '[0]'
        doc: Never valid; present only when the names run past the data section offset.
      - id: padding
        size: _root.header.ofs_data - _io.pos
        doc: |
          Zero bytes up to the data section, which starts 4-byte aligned (2
          bytes in the retail file).
  extra_region:
    doc: |
      The extra-data region: blocks back to back from the end of the
      sequence table to the name table.
    seq:
      - id: blocks
        type: 'extra_block(_index == 0 ? _root.ofs_extra_region : blocks[_index - 1].ofs_end)'
        repeat: until
        repeat-until: _.ofs_end >= _root.header.ofs_name_table
        doc: Every block in file order.
      - id: check_region_end
        size: 0
        if: _io.pos != _root.header.ofs_name_table
        valid:
          eq: '[0]'
        doc: Never valid; present only when the last block does not end exactly at the name table.
  extra_block:
    doc: |
      One extra-data block: a 12-byte header, a list of fixed-size
      commands ended by opcode 0 (end of block) or opcode 8 (an event list
      follows), then for opcode 8 the events up to a zero word. The length
      of a block is not stored: it ends where its commands or events end.
      Where an opcode or an event type of unknown size occurs, the rest of
      the block, up to the next block, is kept as `tail` rather than
      guessed.
    params:
      - id: ofs_block
        type: u4
        doc: Absolute offset of this block.
    seq:
      - id: flags
        type: u4
        doc: |
          A bitfield of unknown meaning (e.g. 0x121, 0x1840e1, 0x200121; 0 in
          64 of the retail file's blocks).
      - id: unknown_04
        type: u4
        doc: Usually 0 (sometimes 0x7f, 0x40000, ...); meaning unknown.
      - id: unknown_08
        type: u4
        doc: Usually 0; meaning unknown.
      - id: commands
        type: extra_command(_io.pos)
        repeat: until
        repeat-until: _.is_end or _.is_event_list or not _.is_known
        doc: The commands, up to the end or event-list command.
      - id: events
        type: extra_event(_io.pos)
        repeat: until
        repeat-until: _.is_terminator or not _.is_known_type
        if: commands.last.is_event_list
        doc: The events, up to the zero word that ends them.
      - id: check_tail_start
        size: 0
        if: has_tail and _io.pos > ofs_next_block
        valid:
          eq: '[0]'
        doc: Never valid; present only when an unknown opcode or event type lies past the next block.
      - id: tail
        size: ofs_next_block - _io.pos
        if: has_tail
        doc: |
          The rest of the block after an opcode or event type whose size is
          not known (0x19, 0x2e, 0x2f and 0x30 in the retail file), up to the
          next block; not decoded.
    instances:
      has_tail:
        value: not commands.last.is_known or (commands.last.is_event_list and not events.last.is_terminator)
        doc: The block contains something of unknown size, so its end comes from the next block.
      ofs_next_block:
        value: next_block.best
        doc: |
          Absolute offset of the next block: the smallest entry `ofs_extra`
          above this block's, or the name table. Only needed for a `tail`.
      next_block:
        pos: ofs_block
        type: next_block_scan(ofs_block)
        doc: The scan over the sequence table behind `ofs_next_block` (reads no bytes).
      ofs_end:
        value: >-
          has_tail ? ofs_next_block :
          commands.last.is_event_list ? events.last.ofs_end : commands.last.ofs_end
        doc: Absolute offset just past this block.
      is_complete:
        value: not has_tail
        doc: Every command and event of the block has a known size.
  extra_command:
    doc: |
      One command of an extra-data block. Its size comes from a 32-entry
      table indexed by `opcode & 0x1f` (published as `count_lut_1` in
      ShenmueDKPy); opcodes 0 and 8 are one word each.
    params:
      - id: ofs
        type: u4
        doc: Absolute offset of the command.
    seq:
      - id: opcode
        type: u1
        doc: The command's first byte.
      - id: operands
        size: len_command - 1
        if: is_known
        doc: The rest of the command (3 zero bytes for opcodes 0 and 8); not decoded.
    instances:
      command_sizes:
        value: '[12, 4, 8, 16, 20, 12, 8, 4, 0, 16, 8, 12, 4, 4, 16, 8, 2, 8, 4, 4, 4, 4, 4, 4, 4, 4, 8, 8, 4, 0, 0, 0]'
        doc: Command size in bytes by `opcode & 0x1f`; 0 = unknown.
      len_command:
        value: 'is_end or is_event_list ? 4 : command_sizes[opcode & 0x1f]'
        doc: Size of this command in bytes, 0 if unknown.
      is_known:
        value: len_command != 0
        doc: The size of this command is known.
      is_end:
        value: opcode == 0
        doc: Opcode 0 ends the block (the word 0).
      is_event_list:
        value: opcode == 8
        doc: Opcode 8 (the word 8) starts the event list.
      ofs_end:
        value: 'ofs + (is_known ? len_command : 1)'
        doc: Absolute offset just past this command.
  extra_event:
    doc: |
      One event of an extra-data block: frame, type, parameter and an
      argument whose size depends on the type. The sizes below hold for
      every block of the retail file in which the type occurs and whose
      events end exactly at the block end; other types have no known size.
      Type 4 with param 5 looks like a footstep event (in A_WALK_L_02 its
      argument's first byte alternates 0 and 1 half a cycle apart).
    params:
      - id: ofs
        type: u4
        doc: Absolute offset of the event.
    seq:
      - id: frame
        type: u2
        doc: Frame at which the event fires (almost always non-decreasing within a block).
      - id: event_type
        type: u1
        doc: The event type; it decides the argument size.
      - id: param
        type: u1
        doc: A parameter of the event; meaning unknown.
      - id: arg
        size: len_arg
        if: not is_terminator and is_known_type
        doc: The argument, `len_arg` bytes; not decoded.
    instances:
      is_terminator:
        value: frame == 0 and event_type == 0 and param == 0
        doc: The zero word that ends the event list.
      len_arg:
        value: >-
          event_type == 0x0a ? 12 :
          (event_type == 0x00 or event_type == 0x03 or event_type == 0x1a) ? 8 :
          (event_type == 0x01 or event_type == 0x02 or event_type == 0x08 or event_type == 0x09
          or event_type == 0x0d or event_type == 0x10 or event_type == 0x2d) ? 0 :
          (event_type == 0x04 or event_type == 0x05 or event_type == 0x06 or event_type == 0x0b
          or event_type == 0x0e or event_type == 0x12 or event_type == 0x13 or event_type == 0x14
          or event_type == 0x16 or event_type == 0x17 or event_type == 0x18 or event_type == 0x1d
          or event_type == 0x1e or event_type == 0x20) ? 4 : -1
        doc: Argument size of this event type in bytes; -1 if not known.
      is_known_type:
        value: len_arg >= 0
        doc: The argument size of this type is known.
      ofs_end:
        value: 'ofs + 4 + (is_terminator or not is_known_type ? 0 : len_arg)'
        doc: Absolute offset just past this event.
  next_block_scan:
    doc: |
      Finds the smallest entry `ofs_extra` above `ofs_block` (or the name
      table offset if there is none) by a running minimum over the sequence
      table; reads no bytes.
    params:
      - id: ofs_block
        type: u4
        doc: Absolute offset of the block whose successor is wanted.
    seq:
      - id: steps
        type: 'next_block_step(ofs_block, _index, _index == 0 ? _root.header.ofs_name_table : steps[_index - 1].best)'
        repeat: expr
        repeat-expr: _root.header.num_entries
        doc: One step per entry.
    instances:
      best:
        value: 'steps.size == 0 ? _root.header.ofs_name_table : steps.last.best'
        doc: The next block's offset.
  next_block_step:
    doc: One step of `next_block_scan`.
    params:
      - id: ofs_block
        type: u4
        doc: Offset of the block being scanned for.
      - id: i_entry
        type: u4
        doc: Entry number.
      - id: prev
        type: u4
        doc: The minimum so far.
    instances:
      candidate:
        value: _root.entries[i_entry].ofs_extra
        doc: This entry's extra-data offset.
      best:
        value: 'candidate > ofs_block and candidate < prev ? candidate : prev'
        doc: The minimum including this entry.
enums:
  record_kind:
    0:
      id: keyframed
      doc: Bone channels with keys and Hermite slopes (blocks 1-5).
    1:
      id: sampled
      doc: One fixed-size record per frame (rig word 0x8000 | rig).
    2:
      id: prop
      doc: Prop/object animation (rig word 0xffff).
  channel_kind:
    0: pos
    1: rot
  axis:
    0: x
    1: y
    2: z
  key_code:
    0:
      id: none
      doc: No words; the key behaves as value 0 with a flat tangent.
    1:
      id: value
      doc: "[value], flat tangent."
    2:
      id: slope_value
      doc: "[slope, value], one slope on both sides."
    3:
      id: slopes_value
      doc: "[slope_in, slope_out, value]."
