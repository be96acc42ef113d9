# This is a generated file! Please edit source .ksy file and use kaitai-struct-compiler to rebuild
# type: ignore

import kaitaistruct
from kaitaistruct import KaitaiStruct, KaitaiStream, BytesIO
from enum import IntEnum


if getattr(kaitaistruct, 'API_VERSION', (0, 9)) < (0, 11):
    raise Exception("Incompatible Kaitai Struct Python API: 0.11 or later is required, but you have %s" % (kaitaistruct.__version__))

class Motn(KaitaiStruct):
    """MOTN is the skeletal animation container of Shenmue. The game keeps all of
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
    
    .. seealso::
       DashGL Tool-ShenmueMotn, README (the block layout) - https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md
    
    
    .. seealso::
       ShenmueDK, motn.cpp (reader) - https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp
    
    
    .. seealso::
       ShenmueDKPy, motn.py (reader) - https://github.com/Shenmue-Mods/ShenmueDKPy/blob/ad8943a5eb613d7632e314443afa5022d0e2d213/files/animation/motn.py
    
    
    .. seealso::
       Shenmue-Mods Knowledgebase, MOTION.BIN file structure - https://github.com/Shenmue-Mods/Knowledgebase/blob/ad31eeb8c09aee4c7187679ea6706c909ba8f2e8/Whats_Shenmue/MOTION_BIN_File_Structure.md
    
    
    .. seealso::
       Source - https://www.shenmuedojo.com/forum/index.php?threads/shenmue-animation-debug-thread.3054/
    """

    class Axis(IntEnum):
        x = 0
        y = 1
        z = 2

    class ChannelKind(IntEnum):
        pos = 0
        rot = 1

    class KeyCode(IntEnum):
        none = 0
        value = 1
        slope_value = 2
        slopes_value = 3

    class RecordKind(IntEnum):
        keyframed = 0
        sampled = 1
        prop = 2
    def __init__(self, _io, _parent=None, _root=None):
        super(Motn, self).__init__(_io)
        self._parent = _parent
        self._root = _root or self
        self._read()

    def _read(self):
        self.header = Motn.FileHeader(self._io, self, self._root)


    def _fetch_instances(self):
        pass
        self.header._fetch_instances()
        _ = self.data_section
        if hasattr(self, '_m_data_section'):
            pass
            self._m_data_section._fetch_instances()

        _ = self.entries
        if hasattr(self, '_m_entries'):
            pass
            for i in range(len(self._m_entries)):
                pass
                self._m_entries[i]._fetch_instances()


        _ = self.extra_data
        if hasattr(self, '_m_extra_data'):
            pass
            self._m_extra_data._fetch_instances()

        _ = self.name_strings
        if hasattr(self, '_m_name_strings'):
            pass
            self._m_name_strings._fetch_instances()

        _ = self.ofs_names
        if hasattr(self, '_m_ofs_names'):
            pass
            for i in range(len(self._m_ofs_names)):
                pass



    class BuildStamp(KaitaiStruct):
        """The last 32 bytes of the file: a ctime-style build date, e.g.
        "Fri Nov 12 16:10:23 1999" and a newline, padded with NULs.
        """
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.BuildStamp, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.text = (KaitaiStream.bytes_terminate(self._io.read_bytes(32), 0, False)).decode(u"ASCII")


        def _fetch_instances(self):
            pass


    class Channel(KaitaiStruct):
        """One track: a bone's channel and axis, with its keys gathered from
        blocks 2-5. Reads no bytes itself.
        """
        def __init__(self, i_channel, _io, _parent=None, _root=None):
            super(Motn.Channel, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.i_channel = i_channel
            self._read()

        def _read(self):
            pass


        def _fetch_instances(self):
            pass

        @property
        def axis(self):
            """The axis."""
            if hasattr(self, '_m_axis'):
                return self._m_axis

            self._m_axis = KaitaiStream.resolve_enum(Motn.Axis, self.slot % 3)
            return getattr(self, '_m_axis', None)

        @property
        def bone_id(self):
            """The bone this track animates."""
            if hasattr(self, '_m_bone_id'):
                return self._m_bone_id

            self._m_bone_id = self._parent.bone_id
            return getattr(self, '_m_bone_id', None)

        @property
        def channel(self):
            """Position or rotation."""
            if hasattr(self, '_m_channel'):
                return self._m_channel

            self._m_channel = KaitaiStream.resolve_enum(Motn.ChannelKind, (0 if self.slot < 3 else 1))
            return getattr(self, '_m_channel', None)

        @property
        def codes(self):
            """This track's block-4 entry."""
            if hasattr(self, '_m_codes'):
                return self._m_codes

            self._m_codes = self._parent._parent._parent.codes[self.i_track]
            return getattr(self, '_m_codes', None)

        @property
        def frames(self):
            """This track's block-3 entry."""
            if hasattr(self, '_m_frames'):
                return self._m_frames

            self._m_frames = self._parent._parent._parent.frames[self.i_track]
            return getattr(self, '_m_frames', None)

        @property
        def i_track(self):
            """Track number within the record (index into blocks 2-5)."""
            if hasattr(self, '_m_i_track'):
                return self._m_i_track

            self._m_i_track = self._parent.ofs_track + self.i_channel
            return getattr(self, '_m_i_track', None)

        @property
        def keys(self):
            """This track's keys with their block-5 words."""
            if hasattr(self, '_m_keys'):
                return self._m_keys

            self._m_keys = self._parent._parent._parent.keys[self.i_track].keys
            return getattr(self, '_m_keys', None)

        @property
        def num_keys(self):
            """Number of keys, the implicit first and last included."""
            if hasattr(self, '_m_num_keys'):
                return self._m_num_keys

            self._m_num_keys = self._parent._parent._parent.num_inner_keys[self.i_track] + 2
            return getattr(self, '_m_num_keys', None)

        @property
        def slot(self):
            """Which channel bit this is, 0 = pos x ... 5 = rot z."""
            if hasattr(self, '_m_slot'):
                return self._m_slot

            self._m_slot = (0 if self.i_channel < self._parent.num_upto_pos_x else (1 if self.i_channel < self._parent.num_upto_pos_y else (2 if self.i_channel < self._parent.num_upto_pos_z else (3 if self.i_channel < self._parent.num_upto_rot_x else (4 if self.i_channel < self._parent.num_upto_rot_y else 5)))))
            return getattr(self, '_m_slot', None)


    class ChannelList(KaitaiStruct):
        """Block 1, exactly `ofs_block2 - 12` bytes."""
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.ChannelList, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.channel_sets = []
            i = 0
            while True:
                _ = Motn.ChannelSet((0 if i == 0 else self.channel_sets[i - 1].ofs_track_end), self._io, self, self._root)
                self.channel_sets.append(_)
                if _.is_terminator:
                    break
                i += 1
            if (not (self._io.is_eof())):
                pass
                self.check_block1_end = self._io.read_bytes(0)
                if not self.check_block1_end == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_block1_end, self._io, u"/types/channel_list/seq/1")



        def _fetch_instances(self):
            pass
            for i in range(len(self.channel_sets)):
                pass
                self.channel_sets[i]._fetch_instances()

            if (not (self._io.is_eof())):
                pass


        @property
        def num_bones(self):
            """Number of animated bones (the terminator excluded)."""
            if hasattr(self, '_m_num_bones'):
                return self._m_num_bones

            self._m_num_bones = len(self.channel_sets) - 1
            return getattr(self, '_m_num_bones', None)


    class ChannelSet(KaitaiStruct):
        """One block-1 word, the channels animated on one bone."""
        def __init__(self, ofs_track, _io, _parent=None, _root=None):
            super(Motn.ChannelSet, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.ofs_track = ofs_track
            self._read()

        def _read(self):
            self.raw = self._io.read_u2le()
            if self.raw & 7 != 0:
                pass
                self.check_reserved_bits = self._io.read_bytes(0)
                if not self.check_reserved_bits == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_reserved_bits, self._io, u"/types/channel_set/seq/1")



        def _fetch_instances(self):
            pass
            if self.raw & 7 != 0:
                pass

            _ = self.channels
            if hasattr(self, '_m_channels'):
                pass
                for i in range(len(self._m_channels)):
                    pass
                    self._m_channels[i]._fetch_instances()



        @property
        def bone_id(self):
            """Bone (node) id, 0-127; ids ascend within a record."""
            if hasattr(self, '_m_bone_id'):
                return self._m_bone_id

            self._m_bone_id = self.raw >> 9
            return getattr(self, '_m_bone_id', None)

        @property
        def channels(self):
            """The tracks of this bone, in file order."""
            if hasattr(self, '_m_channels'):
                return self._m_channels

            self._m_channels = []
            for i in range(self.num_channels):
                self._m_channels.append(Motn.Channel(i, self._io, self, self._root))

            return getattr(self, '_m_channels', None)

        @property
        def has_pos_x(self):
            """Channel bit 0x100."""
            if hasattr(self, '_m_has_pos_x'):
                return self._m_has_pos_x

            self._m_has_pos_x = self.raw & 256 != 0
            return getattr(self, '_m_has_pos_x', None)

        @property
        def has_pos_y(self):
            """Channel bit 0x80."""
            if hasattr(self, '_m_has_pos_y'):
                return self._m_has_pos_y

            self._m_has_pos_y = self.raw & 128 != 0
            return getattr(self, '_m_has_pos_y', None)

        @property
        def has_pos_z(self):
            """Channel bit 0x40."""
            if hasattr(self, '_m_has_pos_z'):
                return self._m_has_pos_z

            self._m_has_pos_z = self.raw & 64 != 0
            return getattr(self, '_m_has_pos_z', None)

        @property
        def has_rot_x(self):
            """Channel bit 0x20."""
            if hasattr(self, '_m_has_rot_x'):
                return self._m_has_rot_x

            self._m_has_rot_x = self.raw & 32 != 0
            return getattr(self, '_m_has_rot_x', None)

        @property
        def has_rot_y(self):
            """Channel bit 0x10."""
            if hasattr(self, '_m_has_rot_y'):
                return self._m_has_rot_y

            self._m_has_rot_y = self.raw & 16 != 0
            return getattr(self, '_m_has_rot_y', None)

        @property
        def has_rot_z(self):
            """Channel bit 0x08."""
            if hasattr(self, '_m_has_rot_z'):
                return self._m_has_rot_z

            self._m_has_rot_z = self.raw & 8 != 0
            return getattr(self, '_m_has_rot_z', None)

        @property
        def is_terminator(self):
            """The 0 word ends block 1."""
            if hasattr(self, '_m_is_terminator'):
                return self._m_is_terminator

            self._m_is_terminator = self.raw == 0
            return getattr(self, '_m_is_terminator', None)

        @property
        def num_channels(self):
            """Number of channels (tracks) of this bone."""
            if hasattr(self, '_m_num_channels'):
                return self._m_num_channels

            self._m_num_channels = self.num_upto_rot_y + (self.raw >> 3 & 1)
            return getattr(self, '_m_num_channels', None)

        @property
        def num_upto_pos_x(self):
            """Set channel bits up to and including pos x."""
            if hasattr(self, '_m_num_upto_pos_x'):
                return self._m_num_upto_pos_x

            self._m_num_upto_pos_x = self.raw >> 8 & 1
            return getattr(self, '_m_num_upto_pos_x', None)

        @property
        def num_upto_pos_y(self):
            """Set channel bits up to and including pos y."""
            if hasattr(self, '_m_num_upto_pos_y'):
                return self._m_num_upto_pos_y

            self._m_num_upto_pos_y = self.num_upto_pos_x + (self.raw >> 7 & 1)
            return getattr(self, '_m_num_upto_pos_y', None)

        @property
        def num_upto_pos_z(self):
            """Set channel bits up to and including pos z."""
            if hasattr(self, '_m_num_upto_pos_z'):
                return self._m_num_upto_pos_z

            self._m_num_upto_pos_z = self.num_upto_pos_y + (self.raw >> 6 & 1)
            return getattr(self, '_m_num_upto_pos_z', None)

        @property
        def num_upto_rot_x(self):
            """Set channel bits up to and including rot x."""
            if hasattr(self, '_m_num_upto_rot_x'):
                return self._m_num_upto_rot_x

            self._m_num_upto_rot_x = self.num_upto_pos_z + (self.raw >> 5 & 1)
            return getattr(self, '_m_num_upto_rot_x', None)

        @property
        def num_upto_rot_y(self):
            """Set channel bits up to and including rot y."""
            if hasattr(self, '_m_num_upto_rot_y'):
                return self._m_num_upto_rot_y

            self._m_num_upto_rot_y = self.num_upto_rot_x + (self.raw >> 4 & 1)
            return getattr(self, '_m_num_upto_rot_y', None)

        @property
        def ofs_track_end(self):
            """Number of the first track after this bone."""
            if hasattr(self, '_m_ofs_track_end'):
                return self._m_ofs_track_end

            self._m_ofs_track_end = self.ofs_track + self.num_channels
            return getattr(self, '_m_ofs_track_end', None)


    class DataSection(KaitaiStruct):
        """The data section: records back to back (2-byte aligned, no padding
        between them) up to the build stamp.
        """
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.DataSection, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.records = []
            i = 0
            while True:
                _ = Motn.Record(self._io.pos(), self._io, self, self._root)
                self.records.append(_)
                if self._io.pos() >= self._root._io.size() - self._root.len_trailer:
                    break
                i += 1
            if self._io.pos() != self._root._io.size() - self._root.len_trailer:
                pass
                self.check_data_end = self._io.read_bytes(0)
                if not self.check_data_end == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_data_end, self._io, u"/types/data_section/seq/1")

            self.trailer = Motn.BuildStamp(self._io, self, self._root)


        def _fetch_instances(self):
            pass
            for i in range(len(self.records)):
                pass
                self.records[i]._fetch_instances()

            if self._io.pos() != self._root._io.size() - self._root.len_trailer:
                pass

            self.trailer._fetch_instances()


    class Entry(KaitaiStruct):
        """One sequence table entry: a named motion. Entries may share a record
        (several entries with the same `ofs_record_rel`).
        
        .. seealso::
           Shenmue-Mods Knowledgebase, MOTION.BIN file structure - https://github.com/Shenmue-Mods/Knowledgebase/blob/ad31eeb8c09aee4c7187679ea6706c909ba8f2e8/Whats_Shenmue/MOTION_BIN_File_Structure.md
        """
        def __init__(self, index, _io, _parent=None, _root=None):
            super(Motn.Entry, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.index = index
            self._read()

        def _read(self):
            self.ofs_record_rel = self._io.read_u4le()
            self.ofs_extra = self._io.read_u4le()


        def _fetch_instances(self):
            pass
            _ = self.extra
            if hasattr(self, '_m_extra'):
                pass
                self._m_extra._fetch_instances()

            _ = self.name
            if hasattr(self, '_m_name'):
                pass

            _ = self.record
            if hasattr(self, '_m_record'):
                pass
                self._m_record._fetch_instances()


        @property
        def extra(self):
            """This entry's extra-data block (possibly shared with other entries)."""
            if hasattr(self, '_m_extra'):
                return self._m_extra

            io = self._root._io
            _pos = io.pos()
            io.seek(self.ofs_extra)
            self._m_extra = Motn.ExtraBlock(self.ofs_extra, io, self, self._root)
            io.seek(_pos)
            return getattr(self, '_m_extra', None)

        @property
        def name(self):
            """The sequence name, e.g. `A_WALK_L_02`."""
            if hasattr(self, '_m_name'):
                return self._m_name

            io = self._root._io
            _pos = io.pos()
            io.seek(self._root.ofs_names[self.index])
            self._m_name = (io.read_bytes_term(0, False, True, True)).decode(u"ASCII")
            io.seek(_pos)
            return getattr(self, '_m_name', None)

        @property
        def ofs_record(self):
            """Absolute offset of the record."""
            if hasattr(self, '_m_ofs_record'):
                return self._m_ofs_record

            self._m_ofs_record = self._root.header.ofs_data + self.ofs_record_rel
            return getattr(self, '_m_ofs_record', None)

        @property
        def record(self):
            """The motion record this entry names."""
            if hasattr(self, '_m_record'):
                return self._m_record

            io = self._root._io
            _pos = io.pos()
            io.seek(self.ofs_record)
            self._m_record = Motn.Record(self.ofs_record, io, self, self._root)
            io.seek(_pos)
            return getattr(self, '_m_record', None)


    class ExtraBlock(KaitaiStruct):
        """One extra-data block: a 12-byte header, a list of fixed-size
        commands ended by opcode 0 (end of block) or opcode 8 (an event list
        follows), then for opcode 8 the events up to a zero word. The length
        of a block is not stored: it ends where its commands or events end.
        Where an opcode or an event type of unknown size occurs, the rest of
        the block, up to the next block, is kept as `tail` rather than
        guessed.
        """
        def __init__(self, ofs_block, _io, _parent=None, _root=None):
            super(Motn.ExtraBlock, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.ofs_block = ofs_block
            self._read()

        def _read(self):
            self.flags = self._io.read_u4le()
            self.unknown_04 = self._io.read_u4le()
            self.unknown_08 = self._io.read_u4le()
            self.commands = []
            i = 0
            while True:
                _ = Motn.ExtraCommand(self._io.pos(), self._io, self, self._root)
                self.commands.append(_)
                if  ((_.is_end) or (_.is_event_list) or ((not (_.is_known)))) :
                    break
                i += 1
            if self.commands[-1].is_event_list:
                pass
                self.events = []
                i = 0
                while True:
                    _ = Motn.ExtraEvent(self._io.pos(), self._io, self, self._root)
                    self.events.append(_)
                    if  ((_.is_terminator) or ((not (_.is_known_type)))) :
                        break
                    i += 1

            if  ((self.has_tail) and (self._io.pos() > self.ofs_next_block)) :
                pass
                self.check_tail_start = self._io.read_bytes(0)
                if not self.check_tail_start == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_tail_start, self._io, u"/types/extra_block/seq/5")

            if self.has_tail:
                pass
                self.tail = self._io.read_bytes(self.ofs_next_block - self._io.pos())



        def _fetch_instances(self):
            pass
            for i in range(len(self.commands)):
                pass
                self.commands[i]._fetch_instances()

            if self.commands[-1].is_event_list:
                pass
                for i in range(len(self.events)):
                    pass
                    self.events[i]._fetch_instances()


            if  ((self.has_tail) and (self._io.pos() > self.ofs_next_block)) :
                pass

            if self.has_tail:
                pass

            _ = self.next_block
            if hasattr(self, '_m_next_block'):
                pass
                self._m_next_block._fetch_instances()


        @property
        def has_tail(self):
            """The block contains something of unknown size, so its end comes from the next block."""
            if hasattr(self, '_m_has_tail'):
                return self._m_has_tail

            self._m_has_tail =  (((not (self.commands[-1].is_known))) or ( ((self.commands[-1].is_event_list) and ((not (self.events[-1].is_terminator)))) )) 
            return getattr(self, '_m_has_tail', None)

        @property
        def is_complete(self):
            """Every command and event of the block has a known size."""
            if hasattr(self, '_m_is_complete'):
                return self._m_is_complete

            self._m_is_complete = (not (self.has_tail))
            return getattr(self, '_m_is_complete', None)

        @property
        def next_block(self):
            """The scan over the sequence table behind `ofs_next_block` (reads no bytes)."""
            if hasattr(self, '_m_next_block'):
                return self._m_next_block

            _pos = self._io.pos()
            self._io.seek(self.ofs_block)
            self._m_next_block = Motn.NextBlockScan(self.ofs_block, self._io, self, self._root)
            self._io.seek(_pos)
            return getattr(self, '_m_next_block', None)

        @property
        def ofs_end(self):
            """Absolute offset just past this block."""
            if hasattr(self, '_m_ofs_end'):
                return self._m_ofs_end

            self._m_ofs_end = (self.ofs_next_block if self.has_tail else (self.events[-1].ofs_end if self.commands[-1].is_event_list else self.commands[-1].ofs_end))
            return getattr(self, '_m_ofs_end', None)

        @property
        def ofs_next_block(self):
            """Absolute offset of the next block: the smallest entry `ofs_extra`
            above this block's, or the name table. Only needed for a `tail`.
            """
            if hasattr(self, '_m_ofs_next_block'):
                return self._m_ofs_next_block

            self._m_ofs_next_block = self.next_block.best
            return getattr(self, '_m_ofs_next_block', None)


    class ExtraCommand(KaitaiStruct):
        """One command of an extra-data block. Its size comes from a 32-entry
        table indexed by `opcode & 0x1f` (published as `count_lut_1` in
        ShenmueDKPy); opcodes 0 and 8 are one word each.
        """
        def __init__(self, ofs, _io, _parent=None, _root=None):
            super(Motn.ExtraCommand, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.ofs = ofs
            self._read()

        def _read(self):
            self.opcode = self._io.read_u1()
            if self.is_known:
                pass
                self.operands = self._io.read_bytes(self.len_command - 1)



        def _fetch_instances(self):
            pass
            if self.is_known:
                pass


        @property
        def command_sizes(self):
            """Command size in bytes by `opcode & 0x1f`; 0 = unknown."""
            if hasattr(self, '_m_command_sizes'):
                return self._m_command_sizes

            self._m_command_sizes = b"\x0C\x04\x08\x10\x14\x0C\x08\x04\x00\x10\x08\x0C\x04\x04\x10\x08\x02\x08\x04\x04\x04\x04\x04\x04\x04\x04\x08\x08\x04\x00\x00\x00"
            return getattr(self, '_m_command_sizes', None)

        @property
        def is_end(self):
            """Opcode 0 ends the block (the word 0)."""
            if hasattr(self, '_m_is_end'):
                return self._m_is_end

            self._m_is_end = self.opcode == 0
            return getattr(self, '_m_is_end', None)

        @property
        def is_event_list(self):
            """Opcode 8 (the word 8) starts the event list."""
            if hasattr(self, '_m_is_event_list'):
                return self._m_is_event_list

            self._m_is_event_list = self.opcode == 8
            return getattr(self, '_m_is_event_list', None)

        @property
        def is_known(self):
            """The size of this command is known."""
            if hasattr(self, '_m_is_known'):
                return self._m_is_known

            self._m_is_known = self.len_command != 0
            return getattr(self, '_m_is_known', None)

        @property
        def len_command(self):
            """Size of this command in bytes, 0 if unknown."""
            if hasattr(self, '_m_len_command'):
                return self._m_len_command

            self._m_len_command = (4 if  ((self.is_end) or (self.is_event_list))  else KaitaiStream.byte_array_index(self.command_sizes, self.opcode & 31))
            return getattr(self, '_m_len_command', None)

        @property
        def ofs_end(self):
            """Absolute offset just past this command."""
            if hasattr(self, '_m_ofs_end'):
                return self._m_ofs_end

            self._m_ofs_end = self.ofs + (self.len_command if self.is_known else 1)
            return getattr(self, '_m_ofs_end', None)


    class ExtraEvent(KaitaiStruct):
        """One event of an extra-data block: frame, type, parameter and an
        argument whose size depends on the type. The sizes below hold for
        every block of the retail file in which the type occurs and whose
        events end exactly at the block end; other types have no known size.
        Type 4 with param 5 looks like a footstep event (in A_WALK_L_02 its
        argument's first byte alternates 0 and 1 half a cycle apart).
        """
        def __init__(self, ofs, _io, _parent=None, _root=None):
            super(Motn.ExtraEvent, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.ofs = ofs
            self._read()

        def _read(self):
            self.frame = self._io.read_u2le()
            self.event_type = self._io.read_u1()
            self.param = self._io.read_u1()
            if  (((not (self.is_terminator))) and (self.is_known_type)) :
                pass
                self.arg = self._io.read_bytes(self.len_arg)



        def _fetch_instances(self):
            pass
            if  (((not (self.is_terminator))) and (self.is_known_type)) :
                pass


        @property
        def is_known_type(self):
            """The argument size of this type is known."""
            if hasattr(self, '_m_is_known_type'):
                return self._m_is_known_type

            self._m_is_known_type = self.len_arg >= 0
            return getattr(self, '_m_is_known_type', None)

        @property
        def is_terminator(self):
            """The zero word that ends the event list."""
            if hasattr(self, '_m_is_terminator'):
                return self._m_is_terminator

            self._m_is_terminator =  ((self.frame == 0) and (self.event_type == 0) and (self.param == 0)) 
            return getattr(self, '_m_is_terminator', None)

        @property
        def len_arg(self):
            """Argument size of this event type in bytes; -1 if not known."""
            if hasattr(self, '_m_len_arg'):
                return self._m_len_arg

            self._m_len_arg = (12 if self.event_type == 10 else (8 if  ((self.event_type == 0) or (self.event_type == 3) or (self.event_type == 26))  else (0 if  ((self.event_type == 1) or (self.event_type == 2) or (self.event_type == 8) or (self.event_type == 9) or (self.event_type == 13) or (self.event_type == 16) or (self.event_type == 45))  else (4 if  ((self.event_type == 4) or (self.event_type == 5) or (self.event_type == 6) or (self.event_type == 11) or (self.event_type == 14) or (self.event_type == 18) or (self.event_type == 19) or (self.event_type == 20) or (self.event_type == 22) or (self.event_type == 23) or (self.event_type == 24) or (self.event_type == 29) or (self.event_type == 30) or (self.event_type == 32))  else -1))))
            return getattr(self, '_m_len_arg', None)

        @property
        def ofs_end(self):
            """Absolute offset just past this event."""
            if hasattr(self, '_m_ofs_end'):
                return self._m_ofs_end

            self._m_ofs_end = (self.ofs + 4) + (0 if  ((self.is_terminator) or ((not (self.is_known_type))))  else self.len_arg)
            return getattr(self, '_m_ofs_end', None)


    class ExtraRegion(KaitaiStruct):
        """The extra-data region: blocks back to back from the end of the
        sequence table to the name table.
        """
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.ExtraRegion, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.blocks = []
            i = 0
            while True:
                _ = Motn.ExtraBlock((self._root.ofs_extra_region if i == 0 else self.blocks[i - 1].ofs_end), self._io, self, self._root)
                self.blocks.append(_)
                if _.ofs_end >= self._root.header.ofs_name_table:
                    break
                i += 1
            if self._io.pos() != self._root.header.ofs_name_table:
                pass
                self.check_region_end = self._io.read_bytes(0)
                if not self.check_region_end == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_region_end, self._io, u"/types/extra_region/seq/1")



        def _fetch_instances(self):
            pass
            for i in range(len(self.blocks)):
                pass
                self.blocks[i]._fetch_instances()

            if self._io.pos() != self._root.header.ofs_name_table:
                pass



    class FileHeader(KaitaiStruct):
        """File header; all offsets are absolute."""
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.FileHeader, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.ofs_sequence_table = self._io.read_u4le()
            if not self.ofs_sequence_table >= 32:
                raise kaitaistruct.ValidationLessThanError(32, self.ofs_sequence_table, self._io, u"/types/file_header/seq/0")
            if not self.ofs_sequence_table <= self._root._io.size():
                raise kaitaistruct.ValidationGreaterThanError(self._root._io.size(), self.ofs_sequence_table, self._io, u"/types/file_header/seq/0")
            self.ofs_name_table = self._io.read_u4le()
            if not self.ofs_name_table >= self.ofs_sequence_table:
                raise kaitaistruct.ValidationLessThanError(self.ofs_sequence_table, self.ofs_name_table, self._io, u"/types/file_header/seq/1")
            if not self.ofs_name_table <= self._root._io.size():
                raise kaitaistruct.ValidationGreaterThanError(self._root._io.size(), self.ofs_name_table, self._io, u"/types/file_header/seq/1")
            self.ofs_data = self._io.read_u4le()
            if not self.ofs_data >= self.ofs_name_table:
                raise kaitaistruct.ValidationLessThanError(self.ofs_name_table, self.ofs_data, self._io, u"/types/file_header/seq/2")
            if not self.ofs_data <= self._root._io.size():
                raise kaitaistruct.ValidationGreaterThanError(self._root._io.size(), self.ofs_data, self._io, u"/types/file_header/seq/2")
            self.attributes = self._io.read_u4le()
            if self.attributes & 4095 == 0:
                pass
                self.check_num_entries = self._io.read_bytes(0)
                if not self.check_num_entries == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_num_entries, self._io, u"/types/file_header/seq/4")

            self.len_file = self._io.read_u4le()
            if not self.len_file == self._root._io.size():
                raise kaitaistruct.ValidationNotEqualError(self._root._io.size(), self.len_file, self._io, u"/types/file_header/seq/5")
            self.reserved = self._io.read_bytes(12)


        def _fetch_instances(self):
            pass
            if self.attributes & 4095 == 0:
                pass


        @property
        def attributes_high(self):
            """Bits 12-31 of `attributes`; their meaning is unknown."""
            if hasattr(self, '_m_attributes_high'):
                return self._m_attributes_high

            self._m_attributes_high = self.attributes >> 12
            return getattr(self, '_m_attributes_high', None)

        @property
        def num_entries(self):
            """Number of entries in the sequence and name tables."""
            if hasattr(self, '_m_num_entries'):
                return self._m_num_entries

            self._m_num_entries = (self.attributes & 4095) - 1
            return getattr(self, '_m_num_entries', None)


    class Key(KaitaiStruct):
        """One key of one track.
        
        .. seealso::
           DashGL Tool-ShenmueMotn, README (the block layout) - https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md
        
        
        
        .. seealso::
           ShenmueDK, motn.cpp (reader) - https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp
        """
        def __init__(self, i_track, i_key, _io, _parent=None, _root=None):
            super(Motn.Key, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.i_track = i_track
            self.i_key = i_key
            self._read()

        def _read(self):
            self.words = []
            for i in range(self.code):
                self.words.append(self._io.read_u2le())



        def _fetch_instances(self):
            pass
            for i in range(len(self.words)):
                pass


        @property
        def code(self):
            """The 2-bit code from block 4, which is also the number of words."""
            if hasattr(self, '_m_code'):
                return self._m_code

            self._m_code = KaitaiStream.byte_array_index(self._parent._parent.codes[self.i_track].packed, self.i_key // 4) >> 6 - 2 * (self.i_key % 4) & 3
            return getattr(self, '_m_code', None)

        @property
        def frame(self):
            """The frame of this key."""
            if hasattr(self, '_m_frame'):
                return self._m_frame

            self._m_frame = (0 if self.i_key == 0 else (self._parent._parent._parent.num_frames - 1 if self.i_key == self._parent._parent.num_inner_keys[self.i_track] + 1 else self._parent._parent.frames[self.i_track].inner[self.i_key - 1]))
            return getattr(self, '_m_frame', None)

        @property
        def interpolation(self):
            """The code as a name."""
            if hasattr(self, '_m_interpolation'):
                return self._m_interpolation

            self._m_interpolation = KaitaiStream.resolve_enum(Motn.KeyCode, self.code)
            return getattr(self, '_m_interpolation', None)

        @property
        def slope_in_word(self):
            """Incoming slope per second, binary16 bits."""
            if hasattr(self, '_m_slope_in_word'):
                return self._m_slope_in_word

            if self.code >= 2:
                pass
                self._m_slope_in_word = self.words[0]

            return getattr(self, '_m_slope_in_word', None)

        @property
        def slope_out_word(self):
            """Outgoing slope per second, binary16 bits."""
            if hasattr(self, '_m_slope_out_word'):
                return self._m_slope_out_word

            if self.code >= 2:
                pass
                self._m_slope_out_word = self.words[self.code - 2]

            return getattr(self, '_m_slope_out_word', None)

        @property
        def value_word(self):
            """The value, binary16 bits."""
            if hasattr(self, '_m_value_word'):
                return self._m_value_word

            if self.code != 0:
                pass
                self._m_value_word = self.words[self.code - 1]

            return getattr(self, '_m_value_word', None)


    class KeyframedBody(KaitaiStruct):
        """Blocks 1-5 of a keyframed record. Each block must end where the next
        one is declared to start (after its alignment byte, if any); a record
        where they do not is rejected at the `*_end` check that fails.
        
        .. seealso::
           DashGL Tool-ShenmueMotn, README (the block layout) - https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md
        
        
        .. seealso::
           ShenmueDK, motn.cpp (reader) - https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp
        """
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.KeyframedBody, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.ofs_block2 = self._io.read_u2le()
            if not self.ofs_block2 >= 14:
                raise kaitaistruct.ValidationLessThanError(14, self.ofs_block2, self._io, u"/types/keyframed_body/seq/0")
            self.ofs_block3 = self._io.read_u2le()
            if not self.ofs_block3 >= self.ofs_block2:
                raise kaitaistruct.ValidationLessThanError(self.ofs_block2, self.ofs_block3, self._io, u"/types/keyframed_body/seq/1")
            self.ofs_block4 = self._io.read_u2le()
            if not self.ofs_block4 >= self.ofs_block3:
                raise kaitaistruct.ValidationLessThanError(self.ofs_block3, self.ofs_block4, self._io, u"/types/keyframed_body/seq/2")
            self.ofs_block5 = self._io.read_u2le()
            if not self.ofs_block5 >= self.ofs_block4:
                raise kaitaistruct.ValidationLessThanError(self.ofs_block4, self.ofs_block5, self._io, u"/types/keyframed_body/seq/3")
            self._raw_block1 = self._io.read_bytes(self.ofs_block2 - 12)
            _io__raw_block1 = KaitaiStream(BytesIO(self._raw_block1))
            self.block1 = Motn.ChannelList(_io__raw_block1, self, self._root)
            self.num_inner_keys = []
            for i in range(self.num_tracks):
                _on = self._parent.frame_info >> 15
                if _on == 0:
                    pass
                    self.num_inner_keys.append(self._io.read_u1())
                elif _on == 1:
                    pass
                    self.num_inner_keys.append(self._io.read_u2le())

            if  ((self.has_u2_frames) and ((self._io.pos() - self._parent.ofs_record) % 2 != 0)) :
                pass
                self.pad_block3 = self._io.read_u1()
                if not self.pad_block3 == 0:
                    raise kaitaistruct.ValidationNotEqualError(0, self.pad_block3, self._io, u"/types/keyframed_body/seq/6")

            if self._io.pos() != self._parent.ofs_record + self.ofs_block3:
                pass
                self.check_block2_end = self._io.read_bytes(0)
                if not self.check_block2_end == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_block2_end, self._io, u"/types/keyframed_body/seq/7")

            self.frames = []
            for i in range(self.num_tracks):
                self.frames.append(Motn.TrackFrames(i, self._io, self, self._root))

            if self._io.pos() != self._parent.ofs_record + self.ofs_block4:
                pass
                self.check_block3_end = self._io.read_bytes(0)
                if not self.check_block3_end == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_block3_end, self._io, u"/types/keyframed_body/seq/9")

            self.codes = []
            for i in range(self.num_tracks):
                self.codes.append(Motn.TrackCodes(i, self._io, self, self._root))

            if (self._io.pos() - self._parent.ofs_record) % 2 != 0:
                pass
                self.pad_block5 = self._io.read_u1()
                if not self.pad_block5 == 0:
                    raise kaitaistruct.ValidationNotEqualError(0, self.pad_block5, self._io, u"/types/keyframed_body/seq/11")

            if self._io.pos() != self._parent.ofs_record + self.ofs_block5:
                pass
                self.check_block4_end = self._io.read_bytes(0)
                if not self.check_block4_end == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_block4_end, self._io, u"/types/keyframed_body/seq/12")

            self.keys = []
            for i in range(self.num_tracks):
                self.keys.append(Motn.TrackKeys(i, self._io, self, self._root))



        def _fetch_instances(self):
            pass
            self.block1._fetch_instances()
            for i in range(len(self.num_inner_keys)):
                pass
                _on = self._parent.frame_info >> 15
                if _on == 0:
                    pass
                elif _on == 1:
                    pass

            if  ((self.has_u2_frames) and ((self._io.pos() - self._parent.ofs_record) % 2 != 0)) :
                pass

            if self._io.pos() != self._parent.ofs_record + self.ofs_block3:
                pass

            for i in range(len(self.frames)):
                pass
                self.frames[i]._fetch_instances()

            if self._io.pos() != self._parent.ofs_record + self.ofs_block4:
                pass

            for i in range(len(self.codes)):
                pass
                self.codes[i]._fetch_instances()

            if (self._io.pos() - self._parent.ofs_record) % 2 != 0:
                pass

            if self._io.pos() != self._parent.ofs_record + self.ofs_block5:
                pass

            for i in range(len(self.keys)):
                pass
                self.keys[i]._fetch_instances()


        @property
        def has_u2_frames(self):
            """Block 3 holds u2 frame numbers."""
            if hasattr(self, '_m_has_u2_frames'):
                return self._m_has_u2_frames

            self._m_has_u2_frames = self._parent.num_frames > 255
            return getattr(self, '_m_has_u2_frames', None)

        @property
        def num_tracks(self):
            """Number of tracks (set channel bits in block 1)."""
            if hasattr(self, '_m_num_tracks'):
                return self._m_num_tracks

            self._m_num_tracks = self.block1.channel_sets[-1].ofs_track_end
            return getattr(self, '_m_num_tracks', None)


    class NameStrings(KaitaiStruct):
        """The NUL-terminated names after the pointer table, and the padding after them."""
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.NameStrings, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.names = []
            for i in range(self._root.header.num_entries):
                self.names.append((self._io.read_bytes_term(0, False, True, True)).decode(u"ASCII"))

            if self._io.pos() > self._root.header.ofs_data:
                pass
                self.check_names_end = self._io.read_bytes(0)
                if not self.check_names_end == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_names_end, self._io, u"/types/name_strings/seq/1")

            self.padding = self._io.read_bytes(self._root.header.ofs_data - self._io.pos())


        def _fetch_instances(self):
            pass
            for i in range(len(self.names)):
                pass

            if self._io.pos() > self._root.header.ofs_data:
                pass



    class NextBlockScan(KaitaiStruct):
        """Finds the smallest entry `ofs_extra` above `ofs_block` (or the name
        table offset if there is none) by a running minimum over the sequence
        table; reads no bytes.
        """
        def __init__(self, ofs_block, _io, _parent=None, _root=None):
            super(Motn.NextBlockScan, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.ofs_block = ofs_block
            self._read()

        def _read(self):
            self.steps = []
            for i in range(self._root.header.num_entries):
                self.steps.append(Motn.NextBlockStep(self.ofs_block, i, (self._root.header.ofs_name_table if i == 0 else self.steps[i - 1].best), self._io, self, self._root))



        def _fetch_instances(self):
            pass
            for i in range(len(self.steps)):
                pass
                self.steps[i]._fetch_instances()


        @property
        def best(self):
            """The next block's offset."""
            if hasattr(self, '_m_best'):
                return self._m_best

            self._m_best = (self._root.header.ofs_name_table if len(self.steps) == 0 else self.steps[-1].best)
            return getattr(self, '_m_best', None)


    class NextBlockStep(KaitaiStruct):
        """One step of `next_block_scan`."""
        def __init__(self, ofs_block, i_entry, prev, _io, _parent=None, _root=None):
            super(Motn.NextBlockStep, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.ofs_block = ofs_block
            self.i_entry = i_entry
            self.prev = prev
            self._read()

        def _read(self):
            pass


        def _fetch_instances(self):
            pass

        @property
        def best(self):
            """The minimum including this entry."""
            if hasattr(self, '_m_best'):
                return self._m_best

            self._m_best = (self.candidate if  ((self.candidate > self.ofs_block) and (self.candidate < self.prev))  else self.prev)
            return getattr(self, '_m_best', None)

        @property
        def candidate(self):
            """This entry's extra-data offset."""
            if hasattr(self, '_m_candidate'):
                return self._m_candidate

            self._m_candidate = self._root.entries[self.i_entry].ofs_extra
            return getattr(self, '_m_candidate', None)


    class PropAngleArray(KaitaiStruct):
        """One axis's per-frame angles."""
        def __init__(self, i_node, i_axis, _io, _parent=None, _root=None):
            super(Motn.PropAngleArray, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.i_node = i_node
            self.i_axis = i_axis
            self._read()

        def _read(self):
            if  ((self.ofs_angles != 0) and (self._io.pos() != self._parent._parent._parent.ofs_record + self.ofs_angles)) :
                pass
                self.check_start = self._io.read_bytes(0)
                if not self.check_start == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_start, self._io, u"/types/prop_angle_array/seq/0")

            if self.ofs_angles != 0:
                pass
                self.samples = []
                for i in range(self._parent._parent.num_samples):
                    self.samples.append(self._io.read_s2le())




        def _fetch_instances(self):
            pass
            if  ((self.ofs_angles != 0) and (self._io.pos() != self._parent._parent._parent.ofs_record + self.ofs_angles)) :
                pass

            if self.ofs_angles != 0:
                pass
                for i in range(len(self.samples)):
                    pass



        @property
        def ofs_angles(self):
            """Where the node says this array starts."""
            if hasattr(self, '_m_ofs_angles'):
                return self._m_ofs_angles

            self._m_ofs_angles = self._parent._parent.nodes[self.i_node].rotation[self.i_axis].ofs_angles
            return getattr(self, '_m_ofs_angles', None)


    class PropAngleAxis(KaitaiStruct):
        """One rotation axis of a prop node."""
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.PropAngleAxis, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.ofs_angles = self._io.read_u2le()
            self.angle = self._io.read_s2le()


        def _fetch_instances(self):
            pass


    class PropBody(KaitaiStruct):
        """A prop/object record (rig word 0xffff): an 8-byte header after the
        rig word, `num_nodes` node records of 32 bytes, then each node's
        arrays in node order (its scale array, then its x, y, z angle
        arrays). Every array has `num_frames + 1` samples. The record is
        therefore exactly `12 + 32 * num_nodes + sum over nodes of
        (scale array ? 6 : 0) * (num_frames + 1) + (number of angle arrays)
        * 2 * (num_frames + 1)` bytes (17 of 17 in the retail file); each
        array must start at the offset its node names (`check_*` fields).
        """
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.PropBody, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.unknown_04 = self._io.read_u2le()
            self.unknown_06 = self._io.read_u2le()
            self.num_nodes = self._io.read_u2le()
            self.unknown_0a = self._io.read_u2le()
            self.nodes = []
            for i in range(self.num_nodes):
                self.nodes.append(Motn.PropNode(self._io, self, self._root))

            self.arrays = []
            for i in range(self.num_nodes):
                self.arrays.append(Motn.PropNodeArrays(i, self._io, self, self._root))



        def _fetch_instances(self):
            pass
            for i in range(len(self.nodes)):
                pass
                self.nodes[i]._fetch_instances()

            for i in range(len(self.arrays)):
                pass
                self.arrays[i]._fetch_instances()


        @property
        def num_samples(self):
            """Samples per array (frames 0 .. num_frames)."""
            if hasattr(self, '_m_num_samples'):
                return self._m_num_samples

            self._m_num_samples = self._parent.num_frames + 1
            return getattr(self, '_m_num_samples', None)


    class PropNode(KaitaiStruct):
        """One 32-byte node record of a prop record."""
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.PropNode, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.ofs_scales = self._io.read_u2le()
            self.scale = []
            for i in range(3):
                self.scale.append(self._io.read_u2le())

            self.rotation = []
            for i in range(3):
                self.rotation.append(Motn.PropAngleAxis(self._io, self, self._root))

            self.position = []
            for i in range(3):
                self.position.append(Motn.PropPositionAxis(self._io, self, self._root))



        def _fetch_instances(self):
            pass
            for i in range(len(self.scale)):
                pass

            for i in range(len(self.rotation)):
                pass
                self.rotation[i]._fetch_instances()

            for i in range(len(self.position)):
                pass
                self.position[i]._fetch_instances()



    class PropNodeArrays(KaitaiStruct):
        """The arrays of one prop node, in file order."""
        def __init__(self, i_node, _io, _parent=None, _root=None):
            super(Motn.PropNodeArrays, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.i_node = i_node
            self._read()

        def _read(self):
            if  ((self.node.position[0].ofs_positions != 0) or (self.node.position[1].ofs_positions != 0) or (self.node.position[2].ofs_positions != 0)) :
                pass
                self.check_position_array = self._io.read_bytes(0)
                if not self.check_position_array == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_position_array, self._io, u"/types/prop_node_arrays/seq/0")

            if  ((self.node.ofs_scales != 0) and (self._io.pos() != self._parent._parent.ofs_record + self.node.ofs_scales)) :
                pass
                self.check_scales_start = self._io.read_bytes(0)
                if not self.check_scales_start == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_scales_start, self._io, u"/types/prop_node_arrays/seq/1")

            if self.node.ofs_scales != 0:
                pass
                self.scales = []
                for i in range(3 * self._parent.num_samples):
                    self.scales.append(self._io.read_u2le())


            self.angles = []
            for i in range(3):
                self.angles.append(Motn.PropAngleArray(self.i_node, i, self._io, self, self._root))



        def _fetch_instances(self):
            pass
            if  ((self.node.position[0].ofs_positions != 0) or (self.node.position[1].ofs_positions != 0) or (self.node.position[2].ofs_positions != 0)) :
                pass

            if  ((self.node.ofs_scales != 0) and (self._io.pos() != self._parent._parent.ofs_record + self.node.ofs_scales)) :
                pass

            if self.node.ofs_scales != 0:
                pass
                for i in range(len(self.scales)):
                    pass


            for i in range(len(self.angles)):
                pass
                self.angles[i]._fetch_instances()


        @property
        def node(self):
            """The node record these arrays belong to."""
            if hasattr(self, '_m_node'):
                return self._m_node

            self._m_node = self._parent.nodes[self.i_node]
            return getattr(self, '_m_node', None)


    class PropPositionAxis(KaitaiStruct):
        """One position axis of a prop node."""
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.PropPositionAxis, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.ofs_positions = self._io.read_u2le()
            self.position = self._io.read_u2le()


        def _fetch_instances(self):
            pass


    class Record(KaitaiStruct):
        """One motion record. The first two words are common to all kinds; the
        rest depends on `kind`.
        
        .. seealso::
           DashGL Tool-ShenmueMotn, README (the block layout) - https://github.com/DashGL/Tool-ShenmueMotn/blob/8eab054bb8df13b3752d93e4a3e7cc6239d666cd/README.md
        
        
        .. seealso::
           ShenmueDK, motn.cpp (reader) - https://github.com/Shenmue-Mods/ShenmueDK/blob/596654248c2b747daec273b0524c49f65eb1812d/src/shendk/files/animation/motn.cpp
        """
        def __init__(self, ofs_record, _io, _parent=None, _root=None):
            super(Motn.Record, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.ofs_record = ofs_record
            self._read()

        def _read(self):
            self.frame_info = self._io.read_u2le()
            self.rig_info = self._io.read_u2le()
            _on = self.kind
            if _on == Motn.RecordKind.keyframed:
                pass
                self.body = Motn.KeyframedBody(self._io, self, self._root)
            elif _on == Motn.RecordKind.prop:
                pass
                self.body = Motn.PropBody(self._io, self, self._root)
            elif _on == Motn.RecordKind.sampled:
                pass
                self.body = Motn.SampledBody(self._io, self, self._root)


        def _fetch_instances(self):
            pass
            _on = self.kind
            if _on == Motn.RecordKind.keyframed:
                pass
                self.body._fetch_instances()
            elif _on == Motn.RecordKind.prop:
                pass
                self.body._fetch_instances()
            elif _on == Motn.RecordKind.sampled:
                pass
                self.body._fetch_instances()

        @property
        def has_wide_key_counts(self):
            """Block 2 holds u2 entries."""
            if hasattr(self, '_m_has_wide_key_counts'):
                return self._m_has_wide_key_counts

            self._m_has_wide_key_counts = self.frame_info & 32768 != 0
            return getattr(self, '_m_has_wide_key_counts', None)

        @property
        def kind(self):
            """What the rest of the record holds."""
            if hasattr(self, '_m_kind'):
                return self._m_kind

            self._m_kind = KaitaiStream.resolve_enum(Motn.RecordKind, (2 if self.rig_info == 65535 else (1 if self.rig_info & 32768 != 0 else 0)))
            return getattr(self, '_m_kind', None)

        @property
        def num_frames(self):
            """Number of frames; keys run from frame 0 to `num_frames - 1`."""
            if hasattr(self, '_m_num_frames'):
                return self._m_num_frames

            self._m_num_frames = self.frame_info & 32767
            return getattr(self, '_m_num_frames', None)

        @property
        def rig_id(self):
            """Rig (skeleton type) id; for a prop record this is 0x7fff."""
            if hasattr(self, '_m_rig_id'):
                return self._m_rig_id

            self._m_rig_id = self.rig_info & 32767
            return getattr(self, '_m_rig_id', None)


    class SampledBody(KaitaiStruct):
        """A record sampled every frame (rig word 0x8000 | rig): a 10-byte header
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
        """
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.SampledBody, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.len_frame = self._io.read_u2le()
            if not self.len_frame >= 6:
                raise kaitaistruct.ValidationLessThanError(6, self.len_frame, self._io, u"/types/sampled_body/seq/0")
            self.mask_bones_0_31 = self._io.read_u4le()
            self.mask_bones_32_47 = self._io.read_u2le()
            self.unknown_0c = self._io.read_u2le()
            if self.len_frame != 2 * self.num_words:
                pass
                self.check_len_frame = self._io.read_bytes(0)
                if not self.check_len_frame == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_len_frame, self._io, u"/types/sampled_body/seq/4")

            self._raw_frames = []
            self.frames = []
            for i in range(self._parent.num_frames):
                self._raw_frames.append(self._io.read_bytes(self.len_frame))
                _io__raw_frames = KaitaiStream(BytesIO(self._raw_frames[i]))
                self.frames.append(Motn.SampledFrame(_io__raw_frames, self, self._root))



        def _fetch_instances(self):
            pass
            if self.len_frame != 2 * self.num_words:
                pass

            for i in range(len(self.frames)):
                pass
                self.frames[i]._fetch_instances()

            _ = self.bones_words
            if hasattr(self, '_m_bones_words'):
                pass
                for i in range(len(self._m_bones_words)):
                    pass
                    self._m_bones_words[i]._fetch_instances()



        @property
        def bones_words(self):
            """Running count of the words the mask selects, bone by bone."""
            if hasattr(self, '_m_bones_words'):
                return self._m_bones_words

            self._m_bones_words = []
            for i in range(48):
                self._m_bones_words.append(Motn.SampledMaskCount(i, (0 if i == 0 else self.bones_words[i - 1].total), self._io, self, self._root))

            return getattr(self, '_m_bones_words', None)

        @property
        def num_words(self):
            """Words per frame the mask selects; `len_frame` must be twice this."""
            if hasattr(self, '_m_num_words'):
                return self._m_num_words

            self._m_num_words = 6 + self.bones_words[-1].total
            return getattr(self, '_m_num_words', None)


    class SampledBone(KaitaiStruct):
        """One bone slot of a sampled frame."""
        def __init__(self, bone_id, _io, _parent=None, _root=None):
            super(Motn.SampledBone, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.bone_id = bone_id
            self._read()

        def _read(self):
            if self.mask.is_present:
                pass
                self.angles = []
                for i in range((1 if self.mask.is_hinge else 3)):
                    self.angles.append(self._io.read_s2le())




        def _fetch_instances(self):
            pass
            if self.mask.is_present:
                pass
                for i in range(len(self.angles)):
                    pass



        @property
        def mask(self):
            """This bone's mask bit and hinge flag."""
            if hasattr(self, '_m_mask'):
                return self._m_mask

            self._m_mask = self._parent._parent.bones_words[self.bone_id]
            return getattr(self, '_m_mask', None)


    class SampledFrame(KaitaiStruct):
        """One frame of a sampled record: the root, then the masked bones in id
        order. Each bone slot 0-47 is listed; a slot whose mask bit is clear
        reads nothing.
        """
        def __init__(self, _io, _parent=None, _root=None):
            super(Motn.SampledFrame, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self._read()

        def _read(self):
            self.root_position = []
            for i in range(3):
                self.root_position.append(self._io.read_u2le())

            self.root_rotation = []
            for i in range(3):
                self.root_rotation.append(self._io.read_s2le())

            self.bones = []
            for i in range(48):
                self.bones.append(Motn.SampledBone(i, self._io, self, self._root))



        def _fetch_instances(self):
            pass
            for i in range(len(self.root_position)):
                pass

            for i in range(len(self.root_rotation)):
                pass

            for i in range(len(self.bones)):
                pass
                self.bones[i]._fetch_instances()



    class SampledMaskCount(KaitaiStruct):
        """One step of the running word count of a sampled record's mask (reads no bytes)."""
        def __init__(self, bone_id, words_before, _io, _parent=None, _root=None):
            super(Motn.SampledMaskCount, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.bone_id = bone_id
            self.words_before = words_before
            self._read()

        def _read(self):
            pass


        def _fetch_instances(self):
            pass

        @property
        def is_hinge(self):
            """A hinge bone (one angle per frame)."""
            if hasattr(self, '_m_is_hinge'):
                return self._m_is_hinge

            self._m_is_hinge =  ((self.bone_id == 7) or (self.bone_id == 14) or (self.bone_id == 28) or (self.bone_id == 34)) 
            return getattr(self, '_m_is_hinge', None)

        @property
        def is_present(self):
            """The mask bit of this bone is set."""
            if hasattr(self, '_m_is_present'):
                return self._m_is_present

            self._m_is_present = (self._parent.mask_bones_0_31 >> self.bone_id & 1 if self.bone_id < 32 else self._parent.mask_bones_32_47 >> self.bone_id - 32 & 1) != 0
            return getattr(self, '_m_is_present', None)

        @property
        def total(self):
            """Words of the bones 0 .. bone_id."""
            if hasattr(self, '_m_total'):
                return self._m_total

            self._m_total = self.words_before + ((1 if self.is_hinge else 3) if self.is_present else 0)
            return getattr(self, '_m_total', None)


    class TrackCodes(KaitaiStruct):
        """One track's 2-bit key codes (block 4), four per byte, first key in the top bits."""
        def __init__(self, i_track, _io, _parent=None, _root=None):
            super(Motn.TrackCodes, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.i_track = i_track
            self._read()

        def _read(self):
            self.packed = self._io.read_bytes((self.num_keys + 3) // 4)
            if KaitaiStream.byte_array_index(self.packed, len(self.packed) - 1) & (1 << 2 * ((4 - self.num_keys % 4) % 4)) - 1 != 0:
                pass
                self.check_unused_bits = self._io.read_bytes(0)
                if not self.check_unused_bits == b"\x00":
                    raise kaitaistruct.ValidationNotEqualError(b"\x00", self.check_unused_bits, self._io, u"/types/track_codes/seq/1")



        def _fetch_instances(self):
            pass
            if KaitaiStream.byte_array_index(self.packed, len(self.packed) - 1) & (1 << 2 * ((4 - self.num_keys % 4) % 4)) - 1 != 0:
                pass


        @property
        def num_keys(self):
            """Number of keys of the track."""
            if hasattr(self, '_m_num_keys'):
                return self._m_num_keys

            self._m_num_keys = self._parent.num_inner_keys[self.i_track] + 2
            return getattr(self, '_m_num_keys', None)


    class TrackFrames(KaitaiStruct):
        """One track's intermediate key frame numbers (block 3)."""
        def __init__(self, i_track, _io, _parent=None, _root=None):
            super(Motn.TrackFrames, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.i_track = i_track
            self._read()

        def _read(self):
            self.inner = []
            for i in range(self._parent.num_inner_keys[self.i_track]):
                _on = (1 if self._parent.has_u2_frames else 0)
                if _on == 0:
                    pass
                    self.inner.append(self._io.read_u1())
                elif _on == 1:
                    pass
                    self.inner.append(self._io.read_u2le())
                if not self.inner[i] <= self._parent._parent.num_frames - 1:
                    raise kaitaistruct.ValidationGreaterThanError(self._parent._parent.num_frames - 1, self.inner[i], self._io, u"/types/track_frames/seq/0")



        def _fetch_instances(self):
            pass
            for i in range(len(self.inner)):
                pass
                _on = (1 if self._parent.has_u2_frames else 0)
                if _on == 0:
                    pass
                elif _on == 1:
                    pass



    class TrackKeys(KaitaiStruct):
        """One track's keys, with their words from block 5."""
        def __init__(self, i_track, _io, _parent=None, _root=None):
            super(Motn.TrackKeys, self).__init__(_io)
            self._parent = _parent
            self._root = _root
            self.i_track = i_track
            self._read()

        def _read(self):
            self.keys = []
            for i in range(self._parent.num_inner_keys[self.i_track] + 2):
                self.keys.append(Motn.Key(self.i_track, i, self._io, self, self._root))



        def _fetch_instances(self):
            pass
            for i in range(len(self.keys)):
                pass
                self.keys[i]._fetch_instances()



    @property
    def data_section(self):
        """The data section walked record by record: the records tile it with no
        gap, so unreferenced ("orphan") records are found too. The 32-byte
        build stamp follows.
        """
        if hasattr(self, '_m_data_section'):
            return self._m_data_section

        _pos = self._io.pos()
        self._io.seek(self.header.ofs_data)
        self._m_data_section = Motn.DataSection(self._io, self, self._root)
        self._io.seek(_pos)
        return getattr(self, '_m_data_section', None)

    @property
    def entries(self):
        """The sequence table, one 8-byte entry per named sequence."""
        if hasattr(self, '_m_entries'):
            return self._m_entries

        _pos = self._io.pos()
        self._io.seek(self.header.ofs_sequence_table)
        self._m_entries = []
        for i in range(self.header.num_entries):
            self._m_entries.append(Motn.Entry(i, self._io, self, self._root))

        self._io.seek(_pos)
        return getattr(self, '_m_entries', None)

    @property
    def extra_data(self):
        """The extra-data region walked block by block: the blocks tile it with
        no gap, so this finds every block whether or not an entry names it.
        """
        if hasattr(self, '_m_extra_data'):
            return self._m_extra_data

        _pos = self._io.pos()
        self._io.seek(self.ofs_extra_region)
        self._m_extra_data = Motn.ExtraRegion(self._io, self, self._root)
        self._io.seek(_pos)
        return getattr(self, '_m_extra_data', None)

    @property
    def len_trailer(self):
        """Length of the build stamp at the end of the file."""
        if hasattr(self, '_m_len_trailer'):
            return self._m_len_trailer

        self._m_len_trailer = 32
        return getattr(self, '_m_len_trailer', None)

    @property
    def name_strings(self):
        """The names, back to back after the pointer table, and the padding up to the data section."""
        if hasattr(self, '_m_name_strings'):
            return self._m_name_strings

        _pos = self._io.pos()
        self._io.seek(self.header.ofs_name_table + 4 * self.header.num_entries)
        self._m_name_strings = Motn.NameStrings(self._io, self, self._root)
        self._io.seek(_pos)
        return getattr(self, '_m_name_strings', None)

    @property
    def ofs_extra_region(self):
        """Absolute offset of the extra-data region, right after the sequence
        table; the region ends at the name table.
        """
        if hasattr(self, '_m_ofs_extra_region'):
            return self._m_ofs_extra_region

        self._m_ofs_extra_region = self.header.ofs_sequence_table + 8 * self.header.num_entries
        return getattr(self, '_m_ofs_extra_region', None)

    @property
    def ofs_names(self):
        """The name pointer table: one absolute offset per entry, in table order.
        The NUL-terminated names follow it directly, back to back.
        """
        if hasattr(self, '_m_ofs_names'):
            return self._m_ofs_names

        _pos = self._io.pos()
        self._io.seek(self.header.ofs_name_table)
        self._m_ofs_names = []
        for i in range(self.header.num_entries):
            self._m_ofs_names.append(self._io.read_u4le())

        self._io.seek(_pos)
        return getattr(self, '_m_ofs_names', None)


