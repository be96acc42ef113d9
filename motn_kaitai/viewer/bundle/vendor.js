/*
Built by tools/viewer-bundle.js (tools/regen) for `motn view`; do not edit.
kaitai-struct 0.11.0 (Apache-2.0), uplot 1.6.32 (MIT), generated/javascript/Motn.js from motn.ksy.
*/
/*
kaitai-struct 0.11.0 runtime, https://github.com/kaitai-io/kaitai_struct_javascript_runtime


                                 Apache License
                           Version 2.0, January 2004
                        http://www.apache.org/licenses/

   TERMS AND CONDITIONS FOR USE, REPRODUCTION, AND DISTRIBUTION

   1. Definitions.

      "License" shall mean the terms and conditions for use, reproduction,
      and distribution as defined by Sections 1 through 9 of this document.

      "Licensor" shall mean the copyright owner or entity authorized by
      the copyright owner that is granting the License.

      "Legal Entity" shall mean the union of the acting entity and all
      other entities that control, are controlled by, or are under common
      control with that entity. For the purposes of this definition,
      "control" means (i) the power, direct or indirect, to cause the
      direction or management of such entity, whether by contract or
      otherwise, or (ii) ownership of fifty percent (50%) or more of the
      outstanding shares, or (iii) beneficial ownership of such entity.

      "You" (or "Your") shall mean an individual or Legal Entity
      exercising permissions granted by this License.

      "Source" form shall mean the preferred form for making modifications,
      including but not limited to software source code, documentation
      source, and configuration files.

      "Object" form shall mean any form resulting from mechanical
      transformation or translation of a Source form, including but
      not limited to compiled object code, generated documentation,
      and conversions to other media types.

      "Work" shall mean the work of authorship, whether in Source or
      Object form, made available under the License, as indicated by a
      copyright notice that is included in or attached to the work
      (an example is provided in the Appendix below).

      "Derivative Works" shall mean any work, whether in Source or Object
      form, that is based on (or derived from) the Work and for which the
      editorial revisions, annotations, elaborations, or other modifications
      represent, as a whole, an original work of authorship. For the purposes
      of this License, Derivative Works shall not include works that remain
      separable from, or merely link (or bind by name) to the interfaces of,
      the Work and Derivative Works thereof.

      "Contribution" shall mean any work of authorship, including
      the original version of the Work and any modifications or additions
      to that Work or Derivative Works thereof, that is intentionally
      submitted to Licensor for inclusion in the Work by the copyright owner
      or by an individual or Legal Entity authorized to submit on behalf of
      the copyright owner. For the purposes of this definition, "submitted"
      means any form of electronic, verbal, or written communication sent
      to the Licensor or its representatives, including but not limited to
      communication on electronic mailing lists, source code control systems,
      and issue tracking systems that are managed by, or on behalf of, the
      Licensor for the purpose of discussing and improving the Work, but
      excluding communication that is conspicuously marked or otherwise
      designated in writing by the copyright owner as "Not a Contribution."

      "Contributor" shall mean Licensor and any individual or Legal Entity
      on behalf of whom a Contribution has been received by Licensor and
      subsequently incorporated within the Work.

   2. Grant of Copyright License. Subject to the terms and conditions of
      this License, each Contributor hereby grants to You a perpetual,
      worldwide, non-exclusive, no-charge, royalty-free, irrevocable
      copyright license to reproduce, prepare Derivative Works of,
      publicly display, publicly perform, sublicense, and distribute the
      Work and such Derivative Works in Source or Object form.

   3. Grant of Patent License. Subject to the terms and conditions of
      this License, each Contributor hereby grants to You a perpetual,
      worldwide, non-exclusive, no-charge, royalty-free, irrevocable
      (except as stated in this section) patent license to make, have made,
      use, offer to sell, sell, import, and otherwise transfer the Work,
      where such license applies only to those patent claims licensable
      by such Contributor that are necessarily infringed by their
      Contribution(s) alone or by combination of their Contribution(s)
      with the Work to which such Contribution(s) was submitted. If You
      institute patent litigation against any entity (including a
      cross-claim or counterclaim in a lawsuit) alleging that the Work
      or a Contribution incorporated within the Work constitutes direct
      or contributory patent infringement, then any patent licenses
      granted to You under this License for that Work shall terminate
      as of the date such litigation is filed.

   4. Redistribution. You may reproduce and distribute copies of the
      Work or Derivative Works thereof in any medium, with or without
      modifications, and in Source or Object form, provided that You
      meet the following conditions:

      (a) You must give any other recipients of the Work or
          Derivative Works a copy of this License; and

      (b) You must cause any modified files to carry prominent notices
          stating that You changed the files; and

      (c) You must retain, in the Source form of any Derivative Works
          that You distribute, all copyright, patent, trademark, and
          attribution notices from the Source form of the Work,
          excluding those notices that do not pertain to any part of
          the Derivative Works; and

      (d) If the Work includes a "NOTICE" text file as part of its
          distribution, then any Derivative Works that You distribute must
          include a readable copy of the attribution notices contained
          within such NOTICE file, excluding those notices that do not
          pertain to any part of the Derivative Works, in at least one
          of the following places: within a NOTICE text file distributed
          as part of the Derivative Works; within the Source form or
          documentation, if provided along with the Derivative Works; or,
          within a display generated by the Derivative Works, if and
          wherever such third-party notices normally appear. The contents
          of the NOTICE file are for informational purposes only and
          do not modify the License. You may add Your own attribution
          notices within Derivative Works that You distribute, alongside
          or as an addendum to the NOTICE text from the Work, provided
          that such additional attribution notices cannot be construed
          as modifying the License.

      You may add Your own copyright statement to Your modifications and
      may provide additional or different license terms and conditions
      for use, reproduction, or distribution of Your modifications, or
      for any such Derivative Works as a whole, provided Your use,
      reproduction, and distribution of the Work otherwise complies with
      the conditions stated in this License.

   5. Submission of Contributions. Unless You explicitly state otherwise,
      any Contribution intentionally submitted for inclusion in the Work
      by You to the Licensor shall be under the terms and conditions of
      this License, without any additional terms or conditions.
      Notwithstanding the above, nothing herein shall supersede or modify
      the terms of any separate license agreement you may have executed
      with Licensor regarding such Contributions.

   6. Trademarks. This License does not grant permission to use the trade
      names, trademarks, service marks, or product names of the Licensor,
      except as required for reasonable and customary use in describing the
      origin of the Work and reproducing the content of the NOTICE file.

   7. Disclaimer of Warranty. Unless required by applicable law or
      agreed to in writing, Licensor provides the Work (and each
      Contributor provides its Contributions) on an "AS IS" BASIS,
      WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or
      implied, including, without limitation, any warranties or conditions
      of TITLE, NON-INFRINGEMENT, MERCHANTABILITY, or FITNESS FOR A
      PARTICULAR PURPOSE. You are solely responsible for determining the
      appropriateness of using or redistributing the Work and assume any
      risks associated with Your exercise of permissions under this License.

   8. Limitation of Liability. In no event and under no legal theory,
      whether in tort (including negligence), contract, or otherwise,
      unless required by applicable law (such as deliberate and grossly
      negligent acts) or agreed to in writing, shall any Contributor be
      liable to You for damages, including any direct, indirect, special,
      incidental, or consequential damages of any character arising as a
      result of this License or out of the use or inability to use the
      Work (including but not limited to damages for loss of goodwill,
      work stoppage, computer failure or malfunction, or any and all
      other commercial damages or losses), even if such Contributor
      has been advised of the possibility of such damages.

   9. Accepting Warranty or Additional Liability. While redistributing
      the Work or Derivative Works thereof, You may choose to offer,
      and charge a fee for, acceptance of support, warranty, indemnity,
      or other liability obligations and/or rights consistent with this
      License. However, in accepting such obligations, You may act only
      on Your own behalf and on Your sole responsibility, not on behalf
      of any other Contributor, and only if You agree to indemnify,
      defend, and hold each Contributor harmless for any liability
      incurred by, or claims asserted against, such Contributor by reason
      of your accepting any such warranty or additional liability.

   END OF TERMS AND CONDITIONS

   APPENDIX: How to apply the Apache License to your work.

      To apply the Apache License to your work, attach the following
      boilerplate notice, with the fields enclosed by brackets "[]"
      replaced with your own identifying information. (Don't include
      the brackets!)  The text should be enclosed in the appropriate
      comment syntax for the file format. We also recommend that a
      file or class name and description of purpose be included on the
      same "printed page" as the copyright notice for easier
      identification within third-party archives.

   Copyright [yyyy] [name of copyright owner]

   Licensed under the Apache License, Version 2.0 (the "License");
   you may not use this file except in compliance with the License.
   You may obtain a copy of the License at

       http://www.apache.org/licenses/LICENSE-2.0

   Unless required by applicable law or agreed to in writing, software
   distributed under the License is distributed on an "AS IS" BASIS,
   WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
   See the License for the specific language governing permissions and
   limitations under the License.
*/
(function (global, factory) {
    typeof exports === 'object' && typeof module !== 'undefined' ? module.exports = factory() :
    typeof define === 'function' && define.amd ? define(factory) :
    (global = typeof globalThis !== 'undefined' ? globalThis : global || self, global.KaitaiStream = factory());
})(this, (function () { 'use strict';

    /******************************************************************************
    Copyright (c) Microsoft Corporation.

    Permission to use, copy, modify, and/or distribute this software for any
    purpose with or without fee is hereby granted.

    THE SOFTWARE IS PROVIDED "AS IS" AND THE AUTHOR DISCLAIMS ALL WARRANTIES WITH
    REGARD TO THIS SOFTWARE INCLUDING ALL IMPLIED WARRANTIES OF MERCHANTABILITY
    AND FITNESS. IN NO EVENT SHALL THE AUTHOR BE LIABLE FOR ANY SPECIAL, DIRECT,
    INDIRECT, OR CONSEQUENTIAL DAMAGES OR ANY DAMAGES WHATSOEVER RESULTING FROM
    LOSS OF USE, DATA OR PROFITS, WHETHER IN AN ACTION OF CONTRACT, NEGLIGENCE OR
    OTHER TORTIOUS ACTION, ARISING OUT OF OR IN CONNECTION WITH THE USE OR
    PERFORMANCE OF THIS SOFTWARE.
    ***************************************************************************** */
    /* global Reflect, Promise, SuppressedError, Symbol, Iterator */

    var extendStatics = function(d, b) {
        extendStatics = Object.setPrototypeOf ||
            ({ __proto__: [] } instanceof Array && function (d, b) { d.__proto__ = b; }) ||
            function (d, b) { for (var p in b) if (Object.prototype.hasOwnProperty.call(b, p)) d[p] = b[p]; };
        return extendStatics(d, b);
    };

    function __extends(d, b) {
        if (typeof b !== "function" && b !== null)
            throw new TypeError("Class extends value " + String(b) + " is not a constructor or null");
        extendStatics(d, b);
        function __() { this.constructor = d; }
        d.prototype = b === null ? Object.create(b) : (__.prototype = b.prototype, new __());
    }

    typeof SuppressedError === "function" ? SuppressedError : function (error, suppressed, message) {
        var e = new Error(message);
        return e.name = "SuppressedError", e.error = error, e.suppressed = suppressed, e;
    };

    // -*- mode: js; js-indent-level: 2; -*-
    /**
     * KaitaiStream is an implementation of Kaitai Struct API for JavaScript.
     * Based on DataStream - https://github.com/kig/DataStream.js .
     */
    var KaitaiStream = /** @class */ (function () {
        /**
         * @param arrayBuffer ArrayBuffer to read from.
         * @param byteOffset Offset from arrayBuffer beginning for the KaitaiStream.
         */
        function KaitaiStream(arrayBuffer, byteOffset) {
            /**
             * Virtual byte length of the KaitaiStream backing buffer.
             * Updated to be max of original buffer size and last written size.
             * If dynamicSize is false is set to buffer size.
             */
            this._byteLength = 0;
            this._byteOffset = 0;
            this.bits = 0;
            this.bitsLeft = 0;
            this._byteOffset = byteOffset || 0;
            if (arrayBuffer instanceof ArrayBuffer) {
                this.buffer = arrayBuffer;
            }
            else if (typeof arrayBuffer == "object") {
                this.dataView = arrayBuffer;
                if (byteOffset) {
                    this._byteOffset += byteOffset;
                }
            }
            else {
                this.buffer = new ArrayBuffer(arrayBuffer || 1);
            }
            this.pos = 0;
            this.alignToByte();
        }
        Object.defineProperty(KaitaiStream.prototype, "buffer", {
            /**
             * Gets the backing ArrayBuffer of the KaitaiStream object.
             *
             * @returns The backing ArrayBuffer.
             */
            get: function () {
                this._trimAlloc();
                return this._buffer;
            },
            /**
             * Sets the backing ArrayBuffer of the KaitaiStream object and updates the
             * DataView to point to the new buffer.
             */
            set: function (v) {
                this._buffer = v;
                this._dataView = new DataView(this._buffer, this._byteOffset);
                this._byteLength = this._buffer.byteLength;
            },
            enumerable: false,
            configurable: true
        });
        Object.defineProperty(KaitaiStream.prototype, "byteOffset", {
            /**
             * Gets the byteOffset of the KaitaiStream object.
             *
             * @returns The byteOffset.
             */
            get: function () {
                return this._byteOffset;
            },
            /**
             * Sets the byteOffset of the KaitaiStream object and updates the DataView to
             * point to the new byteOffset.
             */
            set: function (v) {
                this._byteOffset = v;
                this._dataView = new DataView(this._buffer, this._byteOffset);
                this._byteLength = this._buffer.byteLength;
            },
            enumerable: false,
            configurable: true
        });
        Object.defineProperty(KaitaiStream.prototype, "dataView", {
            /**
             * Gets the backing DataView of the KaitaiStream object.
             *
             * @returns The backing DataView.
             */
            get: function () {
                return this._dataView;
            },
            /**
             * Sets the backing DataView of the KaitaiStream object and updates the buffer
             * and byteOffset to point to the DataView values.
             */
            set: function (v) {
                this._byteOffset = v.byteOffset;
                this._buffer = v.buffer;
                this._dataView = new DataView(this._buffer, this._byteOffset);
                this._byteLength = this._byteOffset + v.byteLength;
            },
            enumerable: false,
            configurable: true
        });
        /**
         * Internal function to trim the KaitaiStream buffer when required.
         * Used for stripping out the extra bytes from the backing buffer when
         * the virtual byteLength is smaller than the buffer byteLength (happens after
         * growing the buffer with writes and not filling the extra space completely).
         */
        KaitaiStream.prototype._trimAlloc = function () {
            if (this._byteLength === this._buffer.byteLength) {
                return;
            }
            var buf = new ArrayBuffer(this._byteLength);
            var dst = new Uint8Array(buf);
            var src = new Uint8Array(this._buffer, 0, dst.length);
            dst.set(src);
            this.buffer = buf;
        };
        // ========================================================================
        // Stream positioning
        // ========================================================================
        /**
         * Returns true if the KaitaiStream seek pointer is at the end of buffer and
         * there's no more data to read.
         *
         * @returns True if the seek pointer is at the end of the buffer.
         */
        KaitaiStream.prototype.isEof = function () {
            return this.pos >= this.size && this.bitsLeft === 0;
        };
        /**
         * Sets the KaitaiStream read/write position to given position.
         * Clamps between 0 and KaitaiStream length.
         *
         * @param pos Position to seek to.
         */
        KaitaiStream.prototype.seek = function (pos) {
            var npos = Math.max(0, Math.min(this.size, pos));
            this.pos = (isNaN(npos) || !isFinite(npos)) ? 0 : npos;
        };
        Object.defineProperty(KaitaiStream.prototype, "size", {
            /**
             * Returns the byte length of the KaitaiStream object.
             *
             * @returns The byte length.
             */
            get: function () {
                return this._byteLength - this._byteOffset;
            },
            enumerable: false,
            configurable: true
        });
        // ========================================================================
        // Integer numbers
        // ========================================================================
        // ------------------------------------------------------------------------
        // Signed
        // ------------------------------------------------------------------------
        /**
         * Reads an 8-bit signed int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readS1 = function () {
            this.ensureBytesLeft(1);
            var v = this._dataView.getInt8(this.pos);
            this.pos += 1;
            return v;
        };
        // ........................................................................
        // Big-endian
        // ........................................................................
        /**
         * Reads a 16-bit big-endian signed int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readS2be = function () {
            this.ensureBytesLeft(2);
            var v = this._dataView.getInt16(this.pos);
            this.pos += 2;
            return v;
        };
        /**
         * Reads a 32-bit big-endian signed int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readS4be = function () {
            this.ensureBytesLeft(4);
            var v = this._dataView.getInt32(this.pos);
            this.pos += 4;
            return v;
        };
        /**
         * Reads a 64-bit big-endian unsigned int from the stream. Note that
         * JavaScript does not support 64-bit integers natively, so it will
         * automatically upgrade internal representation to use IEEE 754
         * double precision float.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readS8be = function () {
            this.ensureBytesLeft(8);
            var v1 = this.readU4be();
            var v2 = this.readU4be();
            if ((v1 & 0x80000000) !== 0) {
                // negative number
                return -(0x100000000 * (v1 ^ 0xffffffff) + (v2 ^ 0xffffffff)) - 1;
            }
            else {
                return 0x100000000 * v1 + v2;
            }
        };
        // ........................................................................
        // Little-endian
        // ........................................................................
        /**
         * Reads a 16-bit little-endian signed int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readS2le = function () {
            this.ensureBytesLeft(2);
            var v = this._dataView.getInt16(this.pos, true);
            this.pos += 2;
            return v;
        };
        /**
         * Reads a 32-bit little-endian signed int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readS4le = function () {
            this.ensureBytesLeft(4);
            var v = this._dataView.getInt32(this.pos, true);
            this.pos += 4;
            return v;
        };
        /**
         * Reads a 64-bit little-endian unsigned int from the stream. Note that
         * JavaScript does not support 64-bit integers natively, so it will
         * automatically upgrade internal representation to use IEEE 754
         * double precision float.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readS8le = function () {
            this.ensureBytesLeft(8);
            var v1 = this.readU4le();
            var v2 = this.readU4le();
            if ((v2 & 0x80000000) !== 0) {
                // negative number
                return -(0x100000000 * (v2 ^ 0xffffffff) + (v1 ^ 0xffffffff)) - 1;
            }
            else {
                return 0x100000000 * v2 + v1;
            }
        };
        // ------------------------------------------------------------------------
        // Unsigned
        // ------------------------------------------------------------------------
        /**
         * Reads an 8-bit unsigned int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readU1 = function () {
            this.ensureBytesLeft(1);
            var v = this._dataView.getUint8(this.pos);
            this.pos += 1;
            return v;
        };
        // ........................................................................
        // Big-endian
        // ........................................................................
        /**
         * Reads a 16-bit big-endian unsigned int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readU2be = function () {
            this.ensureBytesLeft(2);
            var v = this._dataView.getUint16(this.pos);
            this.pos += 2;
            return v;
        };
        /**
         * Reads a 32-bit big-endian unsigned int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readU4be = function () {
            this.ensureBytesLeft(4);
            var v = this._dataView.getUint32(this.pos);
            this.pos += 4;
            return v;
        };
        /**
         * Reads a 64-bit big-endian unsigned int from the stream. Note that
         * JavaScript does not support 64-bit integers natively, so it will
         * automatically upgrade internal representation to use IEEE 754
         * double precision float.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readU8be = function () {
            this.ensureBytesLeft(8);
            var v1 = this.readU4be();
            var v2 = this.readU4be();
            return 0x100000000 * v1 + v2;
        };
        // ........................................................................
        // Little-endian
        // ........................................................................
        /**
         * Reads a 16-bit little-endian unsigned int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readU2le = function () {
            this.ensureBytesLeft(2);
            var v = this._dataView.getUint16(this.pos, true);
            this.pos += 2;
            return v;
        };
        /**
         * Reads a 32-bit little-endian unsigned int from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readU4le = function () {
            this.ensureBytesLeft(4);
            var v = this._dataView.getUint32(this.pos, true);
            this.pos += 4;
            return v;
        };
        /**
         * Reads a 64-bit little-endian unsigned int from the stream. Note that
         * JavaScript does not support 64-bit integers natively, so it will
         * automatically upgrade internal representation to use IEEE 754
         * double precision float.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readU8le = function () {
            this.ensureBytesLeft(8);
            var v1 = this.readU4le();
            var v2 = this.readU4le();
            return 0x100000000 * v2 + v1;
        };
        // ========================================================================
        // Floating point numbers
        // ========================================================================
        // ------------------------------------------------------------------------
        // Big endian
        // ------------------------------------------------------------------------
        /**
         * Reads a 32-bit big-endian float from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readF4be = function () {
            this.ensureBytesLeft(4);
            var v = this._dataView.getFloat32(this.pos);
            this.pos += 4;
            return v;
        };
        /**
         * Reads a 64-bit big-endian float from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readF8be = function () {
            this.ensureBytesLeft(8);
            var v = this._dataView.getFloat64(this.pos);
            this.pos += 8;
            return v;
        };
        // ------------------------------------------------------------------------
        // Little endian
        // ------------------------------------------------------------------------
        /**
         * Reads a 32-bit little-endian float from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readF4le = function () {
            this.ensureBytesLeft(4);
            var v = this._dataView.getFloat32(this.pos, true);
            this.pos += 4;
            return v;
        };
        /**
         * Reads a 64-bit little-endian float from the stream.
         *
         * @returns The read number.
         */
        KaitaiStream.prototype.readF8le = function () {
            this.ensureBytesLeft(8);
            var v = this._dataView.getFloat64(this.pos, true);
            this.pos += 8;
            return v;
        };
        // ------------------------------------------------------------------------
        // Unaligned bit values
        // ------------------------------------------------------------------------
        /**
         * Aligns the stream position to the next byte boundary.
         */
        KaitaiStream.prototype.alignToByte = function () {
            this.bitsLeft = 0;
            this.bits = 0;
        };
        /**
         * @param n The number of bits to read.
         * @returns The read bits.
         * @throws {RangeError}
         */
        KaitaiStream.prototype.readBitsIntBe = function (n) {
            // JS only supports bit operations on 32 bits
            if (n > 32) {
                throw new RangeError("readBitsIntBe: the maximum supported bit length is 32 (tried to read " + n + " bits)");
            }
            var res = 0;
            var bitsNeeded = n - this.bitsLeft;
            this.bitsLeft = -bitsNeeded & 7; // `-bitsNeeded mod 8`
            if (bitsNeeded > 0) {
                // 1 bit  => 1 byte
                // 8 bits => 1 byte
                // 9 bits => 2 bytes
                var bytesNeeded = ((bitsNeeded - 1) >> 3) + 1; // `ceil(bitsNeeded / 8)` (NB: `x >> 3` is `floor(x / 8)`)
                var buf = this.readBytes(bytesNeeded);
                for (var i = 0; i < bytesNeeded; i++) {
                    res = res << 8 | buf[i];
                }
                var newBits = res;
                res = res >>> this.bitsLeft | this.bits << bitsNeeded; // `x << 32` is defined as `x << 0` in JS, but only `0 << 32`
                // can occur here (`n = 32` and `bitsLeft = 0`, this implies
                // `bits = 0` unless changed externally)
                this.bits = newBits; // will be masked at the end of the function
            }
            else {
                res = this.bits >>> -bitsNeeded; // shift unneeded bits out
            }
            var mask = (1 << this.bitsLeft) - 1; // `bitsLeft` is in range 0..7, so `(1 << 32)` does not have to be considered
            this.bits &= mask;
            // always return an unsigned 32-bit integer
            return res >>> 0;
        };
        /**
         * Unused since Kaitai Struct Compiler v0.9+ - compatibility with older versions.
         *
         * @deprecated Use {@link readBitsIntBe} instead.
         * @param n The number of bits to read.
         * @returns The read bits.
         */
        KaitaiStream.prototype.readBitsInt = function (n) {
            return this.readBitsIntBe(n);
        };
        /**
         * @param n The number of bits to read.
         * @returns The read bits.
         * @throws {RangeError}
         */
        KaitaiStream.prototype.readBitsIntLe = function (n) {
            // JS only supports bit operations on 32 bits
            if (n > 32) {
                throw new RangeError("readBitsIntLe: the maximum supported bit length is 32 (tried to read " + n + " bits)");
            }
            var res = 0;
            var bitsNeeded = n - this.bitsLeft;
            if (bitsNeeded > 0) {
                // 1 bit  => 1 byte
                // 8 bits => 1 byte
                // 9 bits => 2 bytes
                var bytesNeeded = ((bitsNeeded - 1) >> 3) + 1; // `ceil(bitsNeeded / 8)` (NB: `x >> 3` is `floor(x / 8)`)
                var buf = this.readBytes(bytesNeeded);
                for (var i = 0; i < bytesNeeded; i++) {
                    res |= buf[i] << (i * 8);
                }
                // NB: in JavaScript, bit shift operators always shift by modulo 32 of the right-hand operand (see
                // https://tc39.es/ecma262/multipage/ecmascript-data-types-and-values.html#sec-numeric-types-number-unsignedRightShift),
                // so `res >>> 32` is equivalent to `res >>> 0` (but we don't want that)
                var newBits = bitsNeeded < 32 ? res >>> bitsNeeded : 0;
                res = res << this.bitsLeft | this.bits;
                this.bits = newBits;
            }
            else {
                res = this.bits;
                this.bits >>>= n;
            }
            this.bitsLeft = -bitsNeeded & 7; // `-bitsNeeded mod 8`
            // always return an unsigned 32-bit integer
            if (n < 32) {
                var mask = (1 << n) - 1;
                res &= mask; // this produces a signed 32-bit int, but the sign bit is cleared
            }
            else {
                res >>>= 0;
            }
            return res;
        };
        // ========================================================================
        // Byte arrays
        // ========================================================================
        /**
         * @param len The number of bytes to read.
         * @returns The read bytes.
         */
        KaitaiStream.prototype.readBytes = function (len) {
            return this.mapUint8Array(len);
        };
        /**
         * @returns The read bytes.
         */
        KaitaiStream.prototype.readBytesFull = function () {
            return this.mapUint8Array(this.size - this.pos);
        };
        /**
         * Reads bytes until the terminator byte is found.
         *
         * @param terminator The terminator byte.
         * @param include True if the terminator should be included with the returned bytes.
         * @param consume True if the terminator should be consumed from the input stream.
         * @param eosError True to throw an error if the end of stream is reached.
         * @returns The read bytes.
         * @throws {string}
         */
        KaitaiStream.prototype.readBytesTerm = function (terminator, include, consume, eosError) {
            var blen = this.size - this.pos;
            var u8 = new Uint8Array(this._buffer, this._byteOffset + this.pos);
            var i;
            for (i = 0; i < blen && u8[i] !== terminator; i++)
                ; // find first zero byte
            if (i === blen) {
                // we've read all the buffer and haven't found the terminator
                if (eosError) {
                    throw new Error("End of stream reached, but no terminator " + terminator + " found");
                }
                else {
                    return this.mapUint8Array(i);
                }
            }
            else {
                var arr = void 0;
                if (include) {
                    arr = this.mapUint8Array(i + 1);
                }
                else {
                    arr = this.mapUint8Array(i);
                }
                if (consume) {
                    this.pos += 1;
                }
                return arr;
            }
        };
        /**
         * Reads bytes until the terminator byte sequence is found.
         *
         * @param terminator The terminator byte sequence.
         * @param include True if the terminator should be included with the returned bytes.
         * @param consume True if the terminator should be consumed from the input stream.
         * @param eosError True to throw an error if the end of stream is reached.
         * @returns The read bytes.
         * @throws {string}
         */
        KaitaiStream.prototype.readBytesTermMulti = function (terminator, include, consume, eosError) {
            var unitSize = terminator.length;
            var data = new Uint8Array(this._buffer, this._byteOffset + this.pos, this.size - this.pos);
            var res = KaitaiStream.bytesTerminateMulti(data, terminator, true);
            this.pos += res.length;
            var termFound = res.length !== 0 &&
                res.length % unitSize === 0 &&
                KaitaiStream.byteArrayCompare(new Uint8Array(res.buffer, res.length - unitSize), terminator) === 0;
            if (termFound) {
                if (!include) {
                    res = new Uint8Array(res.buffer, res.byteOffset, res.length - unitSize);
                }
                if (!consume) {
                    this.pos -= unitSize;
                }
            }
            else if (eosError) {
                throw new Error("End of stream reached, but no terminator " + terminator + " found");
            }
            return res;
        };
        /**
         * Unused since Kaitai Struct Compiler v0.9+ - compatibility with older versions.
         *
         * @param expected The expected bytes.
         * @returns The read bytes.
         * @throws {KaitaiStream.UnexpectedDataError}
         */
        KaitaiStream.prototype.ensureFixedContents = function (expected) {
            var actual = this.readBytes(expected.length);
            if (actual.length !== expected.length) {
                throw new KaitaiStream.UnexpectedDataError(expected, actual);
            }
            var actLen = actual.length;
            for (var i = 0; i < actLen; i++) {
                if (actual[i] !== expected[i]) {
                    throw new KaitaiStream.UnexpectedDataError(expected, actual);
                }
            }
            return actual;
        };
        /**
         * @param data The data.
         * @param padByte The byte to strip.
         * @returns The stripped data.
         */
        KaitaiStream.bytesStripRight = function (data, padByte) {
            var newLen = data.length;
            while (data[newLen - 1] === padByte) {
                newLen--;
            }
            return data.slice(0, newLen);
        };
        /**
         * @param data The data.
         * @param term The terminator.
         * @param include True if the returned bytes should include the terminator.
         * @returns The terminated bytes.
         */
        KaitaiStream.bytesTerminate = function (data, term, include) {
            var newLen = 0;
            var maxLen = data.length;
            while (newLen < maxLen && data[newLen] !== term) {
                newLen++;
            }
            if (include && newLen < maxLen)
                newLen++;
            return data.slice(0, newLen);
        };
        /**
         * @param data The data.
         * @param term The terminator.
         * @param include True if the returned bytes should include the terminator.
         * @returns The terminated bytes.
         */
        KaitaiStream.bytesTerminateMulti = function (data, term, include) {
            var unitSize = term.length;
            if (unitSize === 0) {
                return new Uint8Array();
            }
            var len = data.length;
            var iTerm = 0;
            for (var iData = 0; iData < len;) {
                if (data[iData] !== term[iTerm]) {
                    iData += unitSize - iTerm;
                    iTerm = 0;
                    continue;
                }
                iData++;
                iTerm++;
                if (iTerm === unitSize) {
                    return data.slice(0, iData - (include ? 0 : unitSize));
                }
            }
            return data.slice();
        };
        /**
         * @param arr The bytes.
         * @param encoding The character encoding.
         * @returns The decoded string.
         */
        KaitaiStream.bytesToStr = function (arr, encoding) {
            if (encoding == null || encoding.toLowerCase() === "ascii") {
                return KaitaiStream.createStringFromArray(arr);
            }
            else {
                if (typeof TextDecoder === 'function') {
                    // we're in a browser that supports TextDecoder, or in Node.js 11 or later
                    return (new TextDecoder(encoding)).decode(arr);
                }
                else {
                    // probably we're in Node.js < 11
                    // check if it's supported natively by Node.js Buffer
                    // see https://nodejs.org/docs/latest-v10.x/api/buffer.html#buffer_buffers_and_character_encodings
                    switch (encoding.toLowerCase()) {
                        case 'utf8':
                        case 'utf-8':
                        case 'ucs2':
                        case 'ucs-2':
                        case 'utf16le':
                        case 'utf-16le':
                            return Buffer.from(arr).toString(encoding);
                        default:
                            // unsupported encoding, we'll have to resort to iconv-lite
                            if (typeof KaitaiStream.iconvlite === 'undefined')
                                KaitaiStream.iconvlite = require('iconv-lite');
                            return KaitaiStream.iconvlite.decode(arr, encoding);
                    }
                }
            }
        };
        // ========================================================================
        // Byte array processing
        // ========================================================================
        /**
         * @param data The input bytes.
         * @param key The key byte.
         * @returns The Xor'd bytes.
         */
        KaitaiStream.processXorOne = function (data, key) {
            var r = new Uint8Array(data.length);
            var dl = data.length;
            for (var i = 0; i < dl; i++)
                r[i] = data[i] ^ key;
            return r;
        };
        /**
         * @param data The input bytes.
         * @param key The key bytes.
         * @returns The Xor'd bytes.
         */
        KaitaiStream.processXorMany = function (data, key) {
            var dl = data.length;
            var r = new Uint8Array(dl);
            var kl = key.length;
            var ki = 0;
            for (var i = 0; i < dl; i++) {
                r[i] = data[i] ^ key[ki];
                ki++;
                if (ki >= kl)
                    ki = 0;
            }
            return r;
        };
        /**
         * @param data The input bytes.
         * @param amount The shift amount in bits.
         * @param groupSize The number of bytes in each group.
         * @returns The rotated bytes.
         * @throws {string}
         */
        KaitaiStream.processRotateLeft = function (data, amount, groupSize) {
            if (groupSize !== 1)
                throw new RangeError("unable to rotate group of " + groupSize + " bytes yet");
            var mask = groupSize * 8 - 1;
            var antiAmount = -amount & mask;
            var r = new Uint8Array(data.length);
            for (var i = 0; i < data.length; i++)
                r[i] = (data[i] << amount) & 0xff | (data[i] >> antiAmount);
            return r;
        };
        /**
         * @param buf The input bytes.
         * @returns The uncompressed bytes.
         */
        KaitaiStream.processZlib = function (buf) {
            if (typeof require !== 'undefined') {
                // require is available - we're running under node
                if (typeof KaitaiStream.zlib === 'undefined')
                    KaitaiStream.zlib = require('zlib');
                // use node's zlib module API
                var r = KaitaiStream.zlib.inflateSync(Buffer.from(buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength)));
                return new Uint8Array(r.buffer, r.byteOffset, r.length);
            }
            else {
                // no require() - assume we're running as a web worker in browser.
                // user should have configured KaitaiStream.depUrls.zlib, if not
                // we'll throw.
                if (typeof KaitaiStream.zlib === 'undefined'
                    && typeof KaitaiStream.depUrls.zlib !== 'undefined') {
                    importScripts(KaitaiStream.depUrls.zlib);
                    KaitaiStream.zlib = pako;
                }
                // use pako API
                return KaitaiStream.zlib.inflate(buf);
            }
        };
        // ========================================================================
        // Misc runtime operations
        // ========================================================================
        /**
         * @param a The dividend.
         * @param b The divisor.
         * @returns The result of `a` mod `b`.
         * @throws {string}
         */
        KaitaiStream.mod = function (a, b) {
            if (b <= 0)
                throw new RangeError("mod divisor <= 0");
            var r = a % b;
            if (r < 0)
                r += b;
            return r;
        };
        /**
         * Gets the smallest value in an array.
         *
         * @param arr The input array.
         * @returns The smallest value.
         */
        KaitaiStream.arrayMin = function (arr) {
            var min = arr[0];
            var x;
            for (var i = 1, n = arr.length; i < n; ++i) {
                x = arr[i];
                if (x < min)
                    min = x;
            }
            return min;
        };
        /**
         * Gets the largest value in an array.
         *
         * @param arr The input array.
         * @returns The largest value.
         */
        KaitaiStream.arrayMax = function (arr) {
            var max = arr[0];
            var x;
            for (var i = 1, n = arr.length; i < n; ++i) {
                x = arr[i];
                if (x > max)
                    max = x;
            }
            return max;
        };
        /**
         * Compares two arrays of bytes from left to right.
         *
         * @param a The first array.
         * @param b The second array.
         * @returns `0` if the arrays are the equal, a positive number if `a` is greater than `b`, or a negative number if `a` is less than `b`.
         */
        KaitaiStream.byteArrayCompare = function (a, b) {
            if (a === b)
                return 0;
            var al = a.length;
            var bl = b.length;
            var minLen = al < bl ? al : bl;
            for (var i = 0; i < minLen; i++) {
                var cmp = a[i] - b[i];
                if (cmp !== 0)
                    return cmp;
            }
            // Reached the end of at least one of the arrays
            if (al === bl) {
                return 0;
            }
            else {
                return al - bl;
            }
        };
        /**
         * Ensures that we have at least `length` bytes left in the stream.
         * If not, throws an EOFError.
         *
         * @param length Number of bytes to require.
         * @throws {KaitaiStream.EOFError}
         */
        KaitaiStream.prototype.ensureBytesLeft = function (length) {
            if (this.pos + length > this.size) {
                throw new KaitaiStream.EOFError(length, this.size - this.pos);
            }
        };
        /**
         * Maps a Uint8Array into the KaitaiStream buffer.
         * Nice for quickly reading in data.
         *
         * @param length Number of elements to map.
         * @returns A Uint8Array to the KaitaiStream backing buffer.
         */
        KaitaiStream.prototype.mapUint8Array = function (length) {
            length |= 0;
            this.ensureBytesLeft(length);
            var arr = new Uint8Array(this._buffer, this.byteOffset + this.pos, length);
            this.pos += length;
            return arr;
        };
        /**
         * Creates an array from an array of character codes.
         * Uses String.fromCharCode in chunks for memory efficiency and then concatenates
         * the resulting string chunks.
         *
         * @param array Array of character codes.
         * @returns String created from the character codes.
         */
        KaitaiStream.createStringFromArray = function (array) {
            var chunk_size = 0x8000;
            var chunks = [];
            for (var i = 0; i < array.length; i += chunk_size) {
                var chunk = array.subarray(i, i + chunk_size);
                chunks.push(String.fromCharCode.apply(null, chunk));
            }
            return chunks.join("");
        };
        /**
         * Dependency configuration data. Holds urls for (optional) dynamic loading
         * of code dependencies from a remote server. For use by (static) processing functions.
         *
         * Caller should the supported keys to the asset urls as needed.
         * NOTE: `depUrls` is a static property of KaitaiStream (the factory), like the various
         * processing functions. It is NOT part of the prototype of instances.
         */
        KaitaiStream.depUrls = {
            // processZlib uses this and expected a link to a copy of pako.
            // specifically the pako_inflate.min.js script at:
            // https://raw.githubusercontent.com/nodeca/pako/master/dist/pako_inflate.min.js
            zlib: undefined
        };
        /**
         * Native endianness. Either KaitaiStream.BIG_ENDIAN or KaitaiStream.LITTLE_ENDIAN
         * depending on the platform endianness.
         */
        KaitaiStream.endianness = new Int8Array(new Int16Array([1]).buffer)[0] > 0;
        // ========================================================================
        // Internal implementation details
        // ========================================================================
        KaitaiStream.EOFError = /** @class */ (function (_super) {
            __extends(EOFError, _super);
            /**
             * @param bytesReq The number of bytes requested.
             * @param bytesAvail The number of bytes available.
             */
            function EOFError(bytesReq, bytesAvail) {
                var _this = _super.call(this, "requested " + bytesReq + " bytes, but only " + bytesAvail + " bytes available") || this;
                _this.name = "EOFError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.EOFError.prototype);
                _this.bytesReq = bytesReq;
                _this.bytesAvail = bytesAvail;
                return _this;
            }
            return EOFError;
        }(Error));
        /**
         * Unused since Kaitai Struct Compiler v0.9+ - compatibility with older versions.
         */
        KaitaiStream.UnexpectedDataError = /** @class */ (function (_super) {
            __extends(UnexpectedDataError, _super);
            /**
             * @param expected The expected value.
             * @param actual The actual value.
             */
            function UnexpectedDataError(expected, actual) {
                var _this = _super.call(this, "expected [" + expected + "], but got [" + actual + "]") || this;
                _this.name = "UnexpectedDataError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.UnexpectedDataError.prototype);
                _this.expected = expected;
                _this.actual = actual;
                return _this;
            }
            return UnexpectedDataError;
        }(Error));
        KaitaiStream.UndecidedEndiannessError = /** @class */ (function (_super) {
            __extends(UndecidedEndiannessError, _super);
            function UndecidedEndiannessError() {
                var _this = _super.call(this) || this;
                _this.name = "UndecidedEndiannessError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.UndecidedEndiannessError.prototype);
                return _this;
            }
            return UndecidedEndiannessError;
        }(Error));
        KaitaiStream.ValidationNotEqualError = /** @class */ (function (_super) {
            __extends(ValidationNotEqualError, _super);
            /**
             * @param expected The expected value.
             * @param actual The actual value.
             */
            function ValidationNotEqualError(expected, actual) {
                var _this = _super.call(this, "not equal, expected [" + expected + "], but got [" + actual + "]") || this;
                _this.name = "ValidationNotEqualError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.ValidationNotEqualError.prototype);
                _this.expected = expected;
                _this.actual = actual;
                return _this;
            }
            return ValidationNotEqualError;
        }(Error));
        KaitaiStream.ValidationLessThanError = /** @class */ (function (_super) {
            __extends(ValidationLessThanError, _super);
            /**
             * @param min The minimum allowed value.
             * @param actual The actual value.
             */
            function ValidationLessThanError(min, actual) {
                var _this = _super.call(this, "not in range, min [" + min + "], but got [" + actual + "]") || this;
                _this.name = "ValidationLessThanError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.ValidationLessThanError.prototype);
                _this.min = min;
                _this.actual = actual;
                return _this;
            }
            return ValidationLessThanError;
        }(Error));
        KaitaiStream.ValidationGreaterThanError = /** @class */ (function (_super) {
            __extends(ValidationGreaterThanError, _super);
            /**
             * @param max The maximum allowed value.
             * @param actual The actual value.
             */
            function ValidationGreaterThanError(max, actual) {
                var _this = _super.call(this, "not in range, max [" + max + "], but got [" + actual + "]") || this;
                _this.name = "ValidationGreaterThanError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.ValidationGreaterThanError.prototype);
                _this.max = max;
                _this.actual = actual;
                return _this;
            }
            return ValidationGreaterThanError;
        }(Error));
        KaitaiStream.ValidationNotAnyOfError = /** @class */ (function (_super) {
            __extends(ValidationNotAnyOfError, _super);
            /**
             * @param actual The actual value.
             */
            function ValidationNotAnyOfError(actual) {
                var _this = _super.call(this, "not any of the list, got [" + actual + "]") || this;
                _this.name = "ValidationNotAnyOfError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.ValidationNotAnyOfError.prototype);
                _this.actual = actual;
                return _this;
            }
            return ValidationNotAnyOfError;
        }(Error));
        KaitaiStream.ValidationNotInEnumError = /** @class */ (function (_super) {
            __extends(ValidationNotInEnumError, _super);
            /**
             * @param actual The actual value.
             */
            function ValidationNotInEnumError(actual) {
                var _this = _super.call(this, "not in the enum, got [" + actual + "]") || this;
                _this.name = "ValidationNotInEnumError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.ValidationNotInEnumError.prototype);
                _this.actual = actual;
                return _this;
            }
            return ValidationNotInEnumError;
        }(Error));
        KaitaiStream.ValidationExprError = /** @class */ (function (_super) {
            __extends(ValidationExprError, _super);
            /**
             * @param actual The actual value.
             */
            function ValidationExprError(actual) {
                var _this = _super.call(this, "not matching the expression, got [" + actual + "]") || this;
                _this.name = "ValidationExprError";
                // Workaround https://www.typescriptlang.org/docs/handbook/2/classes.html#inheriting-built-in-types
                Object.setPrototypeOf(_this, KaitaiStream.ValidationExprError.prototype);
                _this.actual = actual;
                return _this;
            }
            return ValidationExprError;
        }(Error));
        return KaitaiStream;
    }());

    return KaitaiStream;

}));
/*
uPlot 1.6.32, https://github.com/leeoniya/uPlot

The MIT License (MIT)

Copyright (c) 2022 Leon Sorokin

Permission is hereby granted, free of charge, to any person obtaining a copy
of this software and associated documentation files (the "Software"), to deal
in the Software without restriction, including without limitation the rights
to use, copy, modify, merge, publish, distribute, sublicense, and/or sell
copies of the Software, and to permit persons to whom the Software is
furnished to do so, subject to the following conditions:

The above copyright notice and this permission notice shall be included in
all copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN
THE SOFTWARE.
*/
/*! https://github.com/leeoniya/uPlot (v1.6.32) */
var uPlot=function(){"use strict";const l="u-off",e="u-label",t="width",n="height",i="top",o="bottom",s="left",r="right",u="#000",a=u+"0",f="mousemove",c="mousedown",h="mouseup",d="mouseenter",p="mouseleave",m="dblclick",g="change",x="dppxchange",w="--",_="undefined"!=typeof window,b=_?document:null,v=_?window:null,k=_?navigator:null;let y,M;function S(l,e){if(null!=e){let t=l.classList;!t.contains(e)&&t.add(e)}}function T(l,e){let t=l.classList;t.contains(e)&&t.remove(e)}function E(l,e,t){l.style[e]=t+"px"}function z(l,e,t,n){let i=b.createElement(l);return null!=e&&S(i,e),null!=t&&t.insertBefore(i,n),i}function D(l,e){return z("div",l,e)}const P=new WeakMap;function A(e,t,n,i,o){let s="translate("+t+"px,"+n+"px)";s!=P.get(e)&&(e.style.transform=s,P.set(e,s),0>t||0>n||t>i||n>o?S(e,l):T(e,l))}const W=new WeakMap;function Y(l,e,t){let n=e+t;n!=W.get(l)&&(W.set(l,n),l.style.background=e,l.style.borderColor=t)}const C=new WeakMap;function H(l,e,t,n){let i=e+""+t;i!=C.get(l)&&(C.set(l,i),l.style.height=t+"px",l.style.width=e+"px",l.style.marginLeft=n?-e/2+"px":0,l.style.marginTop=n?-t/2+"px":0)}const F={passive:!0},R={...F,capture:!0};function G(l,e,t,n){e.addEventListener(l,t,n?R:F)}function I(l,e,t){e.removeEventListener(l,t,F)}function L(l,e,t,n){let i;t=t||0;let o=2147483647>=(n=n||e.length-1);for(;n-t>1;)i=o?t+n>>1:sl((t+n)/2),l>e[i]?t=i:n=i;return l-e[t]>e[n]-l?n:t}function O(l){return(e,t,n)=>{let i=-1,o=-1;for(let o=t;n>=o;o++)if(l(e[o])){i=o;break}for(let i=n;i>=t;i--)if(l(e[i])){o=i;break}return[i,o]}}_&&function l(){let e=devicePixelRatio;y!=e&&(y=e,M&&I(g,M,l),M=matchMedia(`(min-resolution: ${y-.001}dppx) and (max-resolution: ${y+.001}dppx)`),G(g,M,l),v.dispatchEvent(new CustomEvent(x)))}();const N=l=>null!=l,j=l=>null!=l&&l>0,U=O(N),V=O(j);function B(l,e,t,n){let i=hl(l),o=hl(e);l==e&&(-1==i?(l*=t,e/=t):(l/=t,e*=t));let s=10==t?dl:pl,r=1==o?ul:sl,u=(1==i?sl:ul)(s(ol(l))),a=r(s(ol(e))),f=cl(t,u),c=cl(t,a);return 10==t&&(0>u&&(f=Al(f,-u)),0>a&&(c=Al(c,-a))),n||2==t?(l=f*i,e=c*o):(l=Pl(l,f),e=Dl(e,c)),[l,e]}function $(l,e,t,n){let i=B(l,e,t,n);return 0==l&&(i[0]=0),0==e&&(i[1]=0),i}const J=.1,q={mode:3,pad:J},K={pad:0,soft:null,mode:0},X={min:K,max:K};function Z(l,e,t,n){return Ol(t)?ll(l,e,t):(K.pad=t,K.soft=n?0:null,K.mode=n?3:0,ll(l,e,X))}function Q(l,e){return null==l?e:l}function ll(l,e,t){let n=t.min,i=t.max,o=Q(n.pad,0),s=Q(i.pad,0),r=Q(n.hard,-gl),u=Q(i.hard,gl),a=Q(n.soft,gl),f=Q(i.soft,-gl),c=Q(n.mode,0),h=Q(i.mode,0),d=e-l,p=dl(d),m=fl(ol(l),ol(e)),g=dl(m),x=ol(g-p);(1e-24>d||x>10)&&(d=0,0!=l&&0!=e||(d=1e-24,2==c&&a!=gl&&(o=0),2==h&&f!=-gl&&(s=0)));let w=d||m||1e3,_=dl(w),b=cl(10,sl(_)),v=Al(Pl(l-w*(0==d?0==l?.1:1:o),b/10),24),k=a>l||1!=c&&(3!=c||v>a)&&(2!=c||a>v)?gl:a,y=fl(r,k>v&&l>=k?k:al(k,v)),M=Al(Dl(e+w*(0==d?0==e?.1:1:s),b/10),24),S=e>f||1!=h&&(3!=h||f>M)&&(2!=h||M>f)?-gl:f,T=al(u,M>S&&S>=e?S:fl(S,M));return y==T&&0==y&&(T=100),[y,T]}const el=new Intl.NumberFormat(_?k.language:"en-US"),tl=l=>el.format(l),nl=Math,il=nl.PI,ol=nl.abs,sl=nl.floor,rl=nl.round,ul=nl.ceil,al=nl.min,fl=nl.max,cl=nl.pow,hl=nl.sign,dl=nl.log10,pl=nl.log2,ml=(l,e=1)=>nl.asinh(l/e),gl=1/0;function xl(l){return 1+(0|dl((l^l>>31)-(l>>31)))}function wl(l,e,t){return al(fl(l,e),t)}function _l(l){return"function"==typeof l}function bl(l){return _l(l)?l:()=>l}const vl=l=>l,kl=(l,e)=>e,yl=()=>null,Ml=()=>!0,Sl=(l,e)=>l==e,Tl=/\.\d*?(?=9{6,}|0{6,})/gm,El=l=>{if(Il(l)||Wl.has(l))return l;const e=""+l,t=e.match(Tl);if(null==t)return l;let n=t[0].length-1;if(-1!=e.indexOf("e-")){let[l,t]=e.split("e");return+`${El(l)}e${t}`}return Al(l,n)};function zl(l,e){return El(Al(El(l/e))*e)}function Dl(l,e){return El(ul(El(l/e))*e)}function Pl(l,e){return El(sl(El(l/e))*e)}function Al(l,e=0){if(Il(l))return l;let t=10**e;return rl(l*t*(1+Number.EPSILON))/t}const Wl=new Map;function Yl(l){return((""+l).split(".")[1]||"").length}function Cl(l,e,t,n){let i=[],o=n.map(Yl);for(let s=e;t>s;s++){let e=ol(s),t=Al(cl(l,s),e);for(let r=0;n.length>r;r++){let u=10==l?+`${n[r]}e${s}`:n[r]*t,a=(0>s?e:0)+(o[r]>s?o[r]:0),f=10==l?u:Al(u,a);i.push(f),Wl.set(f,a)}}return i}const Hl={},Fl=[],Rl=[null,null],Gl=Array.isArray,Il=Number.isInteger;function Ll(l){return"string"==typeof l}function Ol(l){let e=!1;if(null!=l){let t=l.constructor;e=null==t||t==Object}return e}function Nl(l){return null!=l&&"object"==typeof l}const jl=Object.getPrototypeOf(Uint8Array),Ul="__proto__";function Vl(l,e=Ol){let t;if(Gl(l)){let n=l.find((l=>null!=l));if(Gl(n)||e(n)){t=Array(l.length);for(let n=0;l.length>n;n++)t[n]=Vl(l[n],e)}else t=l.slice()}else if(l instanceof jl)t=l.slice();else if(e(l)){t={};for(let n in l)n!=Ul&&(t[n]=Vl(l[n],e))}else t=l;return t}function Bl(l){let e=arguments;for(let t=1;e.length>t;t++){let n=e[t];for(let e in n)e!=Ul&&(Ol(l[e])?Bl(l[e],Vl(n[e])):l[e]=Vl(n[e]))}return l}function $l(l,e,t){for(let n,i=0,o=-1;e.length>i;i++){let s=e[i];if(s>o){for(n=s-1;n>=0&&null==l[n];)l[n--]=null;for(n=s+1;t>n&&null==l[n];)l[o=n++]=null}}}const Jl="undefined"==typeof queueMicrotask?l=>Promise.resolve().then(l):queueMicrotask,ql=["January","February","March","April","May","June","July","August","September","October","November","December"],Kl=["Sunday","Monday","Tuesday","Wednesday","Thursday","Friday","Saturday"];function Xl(l){return l.slice(0,3)}const Zl=Kl.map(Xl),Ql=ql.map(Xl),le={MMMM:ql,MMM:Ql,WWWW:Kl,WWW:Zl};function ee(l){return(10>l?"0":"")+l}const te={YYYY:l=>l.getFullYear(),YY:l=>(l.getFullYear()+"").slice(2),MMMM:(l,e)=>e.MMMM[l.getMonth()],MMM:(l,e)=>e.MMM[l.getMonth()],MM:l=>ee(l.getMonth()+1),M:l=>l.getMonth()+1,DD:l=>ee(l.getDate()),D:l=>l.getDate(),WWWW:(l,e)=>e.WWWW[l.getDay()],WWW:(l,e)=>e.WWW[l.getDay()],HH:l=>ee(l.getHours()),H:l=>l.getHours(),h:l=>{let e=l.getHours();return 0==e?12:e>12?e-12:e},AA:l=>12>l.getHours()?"AM":"PM",aa:l=>12>l.getHours()?"am":"pm",a:l=>12>l.getHours()?"a":"p",mm:l=>ee(l.getMinutes()),m:l=>l.getMinutes(),ss:l=>ee(l.getSeconds()),s:l=>l.getSeconds(),fff:l=>function(l){return(10>l?"00":100>l?"0":"")+l}(l.getMilliseconds())};function ne(l,e){e=e||le;let t,n=[],i=/\{([a-z]+)\}|[^{]+/gi;for(;t=i.exec(l);)n.push("{"==t[0][0]?te[t[1]]:t[0]);return l=>{let t="";for(let i=0;n.length>i;i++)t+="string"==typeof n[i]?n[i]:n[i](l,e);return t}}const ie=(new Intl.DateTimeFormat).resolvedOptions().timeZone,oe=l=>l%1==0,se=[1,2,2.5,5],re=Cl(10,-32,0,se),ue=Cl(10,0,32,se),ae=ue.filter(oe),fe=re.concat(ue),ce="{YYYY}",he="\n"+ce,de="{M}/{D}",pe="\n"+de,me=pe+"/{YY}",ge="{aa}",xe="{h}:{mm}"+ge,we="\n"+xe,_e=":{ss}",be=null;function ve(l){let e=1e3*l,t=60*e,n=60*t,i=24*n,o=30*i,s=365*i;return[(1==l?Cl(10,0,3,se).filter(oe):Cl(10,-3,0,se)).concat([e,5*e,10*e,15*e,30*e,t,5*t,10*t,15*t,30*t,n,2*n,3*n,4*n,6*n,8*n,12*n,i,2*i,3*i,4*i,5*i,6*i,7*i,8*i,9*i,10*i,15*i,o,2*o,3*o,4*o,6*o,s,2*s,5*s,10*s,25*s,50*s,100*s]),[[s,ce,be,be,be,be,be,be,1],[28*i,"{MMM}",he,be,be,be,be,be,1],[i,de,he,be,be,be,be,be,1],[n,"{h}"+ge,me,be,pe,be,be,be,1],[t,xe,me,be,pe,be,be,be,1],[e,_e,me+" "+xe,be,pe+" "+xe,be,we,be,1],[l,_e+".{fff}",me+" "+xe,be,pe+" "+xe,be,we,be,1]],function(e){return(r,u,a,f,c,h)=>{let d=[],p=c>=s,m=c>=o&&s>c,g=e(a),x=Al(g*l,3),w=Pe(g.getFullYear(),p?0:g.getMonth(),m||p?1:g.getDate()),_=Al(w*l,3);if(m||p){let t=m?c/o:0,n=p?c/s:0,i=x==_?x:Al(Pe(w.getFullYear()+n,w.getMonth()+t,1)*l,3),r=new Date(rl(i/l)),u=r.getFullYear(),a=r.getMonth();for(let o=0;f>=i;o++){let s=Pe(u+n*o,a+t*o,1),r=s-e(Al(s*l,3));i=Al((+s+r)*l,3),i>f||d.push(i)}}else{let o=i>c?c:i,s=_+(sl(a)-sl(x))+Dl(x-_,o);d.push(s);let p=e(s),m=p.getHours()+p.getMinutes()/t+p.getSeconds()/n,g=c/n,w=h/r.axes[u]._space;for(;s=Al(s+c,1==l?0:3),f>=s;)if(g>1){let l=sl(Al(m+g,6))%24,t=e(s).getHours()-l;t>1&&(t=-1),s-=t*n,m=(m+g)%24,.7>Al((s-d[d.length-1])/c,3)*w||d.push(s)}else d.push(s)}return d}}]}const[ke,ye,Me]=ve(1),[Se,Te,Ee]=ve(.001);function ze(l,e){return l.map((l=>l.map(((t,n)=>0==n||8==n||null==t?t:e(1==n||0==l[8]?t:l[1]+t)))))}function De(l,e){return(t,n,i,o,s)=>{let r,u,a,f,c,h,d=e.find((l=>s>=l[0]))||e[e.length-1];return n.map((e=>{let t=l(e),n=t.getFullYear(),i=t.getMonth(),o=t.getDate(),s=t.getHours(),p=t.getMinutes(),m=t.getSeconds(),g=n!=r&&d[2]||i!=u&&d[3]||o!=a&&d[4]||s!=f&&d[5]||p!=c&&d[6]||m!=h&&d[7]||d[1];return r=n,u=i,a=o,f=s,c=p,h=m,g(t)}))}}function Pe(l,e,t){return new Date(l,e,t)}function Ae(l,e){return e(l)}function We(l,e){return(t,n,i,o)=>null==o?w:e(l(n))}Cl(2,-53,53,[1]);const Ye={show:!0,live:!0,isolate:!1,mount:()=>{},markers:{show:!0,width:2,stroke:function(l,e){let t=l.series[e];return t.width?t.stroke(l,e):t.points.width?t.points.stroke(l,e):null},fill:function(l,e){return l.series[e].fill(l,e)},dash:"solid"},idx:null,idxs:null,values:[]},Ce=[0,0];function He(l,e,t,n=!0){return l=>{0==l.button&&(!n||l.target==e)&&t(l)}}function Fe(l,e,t,n=!0){return l=>{(!n||l.target==e)&&t(l)}}const Re={show:!0,x:!0,y:!0,lock:!1,move:function(l,e,t){return Ce[0]=e,Ce[1]=t,Ce},points:{one:!1,show:function(l,e){let i=l.cursor.points,o=D(),s=i.size(l,e);E(o,t,s),E(o,n,s);let r=s/-2;E(o,"marginLeft",r),E(o,"marginTop",r);let u=i.width(l,e,s);return u&&E(o,"borderWidth",u),o},size:function(l,e){return l.series[e].points.size},width:0,stroke:function(l,e){let t=l.series[e].points;return t._stroke||t._fill},fill:function(l,e){let t=l.series[e].points;return t._fill||t._stroke}},bind:{mousedown:He,mouseup:He,click:He,dblclick:He,mousemove:Fe,mouseleave:Fe,mouseenter:Fe},drag:{setScale:!0,x:!0,y:!1,dist:0,uni:null,click:(l,e)=>{e.stopPropagation(),e.stopImmediatePropagation()},_x:!1,_y:!1},focus:{dist:(l,e,t,n,i)=>n-i,prox:-1,bias:0},hover:{skip:[void 0],prox:null,bias:0},left:-10,top:-10,idx:null,dataIdx:null,idxs:null,event:null},Ge={show:!0,stroke:"rgba(0,0,0,0.07)",width:2},Ie=Bl({},Ge,{filter:kl}),Le=Bl({},Ie,{size:10}),Oe=Bl({},Ge,{show:!1}),Ne='12px system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, "Noto Sans", sans-serif, "Apple Color Emoji", "Segoe UI Emoji", "Segoe UI Symbol", "Noto Color Emoji"',je="bold "+Ne,Ue={show:!0,scale:"x",stroke:u,space:50,gap:5,alignTo:1,size:50,labelGap:0,labelSize:30,labelFont:je,side:2,grid:Ie,ticks:Le,border:Oe,font:Ne,lineGap:1.5,rotate:0},Ve={show:!0,scale:"x",auto:!1,sorted:1,min:gl,max:-gl,idxs:[]};function Be(l,e){return e.map((l=>null==l?"":tl(l)))}function $e(l,e,t,n,i,o,s){let r=[],u=Wl.get(i)||0;for(let l=t=s?t:Al(Dl(t,i),u);n>=l;l=Al(l+i,u))r.push(Object.is(l,-0)?0:l);return r}function Je(l,e,t,n,i){const o=[],s=l.scales[l.axes[e].scale].log,r=sl((10==s?dl:pl)(t));i=cl(s,r),10==s&&(i=fe[L(i,fe)]);let u=t,a=i*s;10==s&&(a=fe[L(a,fe)]);do{o.push(u),u+=i,10!=s||Wl.has(u)||(u=Al(u,Wl.get(i))),a>u||(a=(i=u)*s,10==s&&(a=fe[L(a,fe)]))}while(n>=u);return o}function qe(l,e,t,n,i){let o=l.scales[l.axes[e].scale].asinh,s=n>o?Je(l,e,fl(o,t),n,i):[o],r=0>n||t>0?[]:[0];return(-o>t?Je(l,e,fl(o,-n),-t,i):[o]).reverse().map((l=>-l)).concat(r,s)}const Ke=/./,Xe=/[12357]/,Ze=/[125]/,Qe=/1/,lt=(l,e,t,n)=>l.map(((l,i)=>4==e&&0==l||i%n==0&&t.test(l.toExponential()[0>l?1:0])?l:null));function et(l,e,t){let n=l.axes[t],i=n.scale,o=l.scales[i],s=l.valToPos,r=n._space,u=s(10,i),a=s(9,i)-u<r?s(7,i)-u<r?s(5,i)-u<r?Qe:Ze:Xe:Ke;if(a==Qe){let l=ol(s(1,i)-u);if(r>l)return lt(e.slice().reverse(),o.distr,a,ul(r/l)).reverse()}return lt(e,o.distr,a,1)}function tt(l,e,t){let n=l.axes[t],i=n.scale,o=n._space,s=l.valToPos,r=ol(s(1,i)-s(2,i));return o>r?lt(e.slice().reverse(),3,Ke,ul(o/r)).reverse():e}function nt(l,e,t,n){return null==n?w:null==e?"":tl(e)}const it={show:!0,scale:"y",stroke:u,space:30,gap:5,alignTo:1,size:50,labelGap:0,labelSize:30,labelFont:je,side:3,grid:Ie,ticks:Le,border:Oe,font:Ne,lineGap:1.5,rotate:0},ot={scale:null,auto:!0,sorted:0,min:gl,max:-gl},st=(l,e,t,n,i)=>i,rt={show:!0,auto:!0,sorted:0,gaps:st,alpha:1,facets:[Bl({},ot,{scale:"x"}),Bl({},ot,{scale:"y"})]},ut={scale:"y",auto:!0,sorted:0,show:!0,spanGaps:!1,gaps:st,alpha:1,points:{show:function(l,e){let{scale:t,idxs:n}=l.series[0],i=l._data[0],o=l.valToPos(i[n[0]],t,!0),s=l.valToPos(i[n[1]],t,!0);return ol(s-o)/(l.series[e].points.space*y)>=n[1]-n[0]},filter:null},values:null,min:gl,max:-gl,idxs:[],path:null,clip:null};function at(l,e,t){return t/10}const ft={time:!0,auto:!0,distr:1,log:10,asinh:1,min:null,max:null,dir:1,ori:0},ct=Bl({},ft,{time:!1,ori:1}),ht={};function dt(l){let e=ht[l];return e||(e={key:l,plots:[],sub(l){e.plots.push(l)},unsub(l){e.plots=e.plots.filter((e=>e!=l))},pub(l,t,n,i,o,s,r){for(let u=0;e.plots.length>u;u++)e.plots[u]!=t&&e.plots[u].pub(l,t,n,i,o,s,r)}},null!=l&&(ht[l]=e)),e}function pt(l,e,t){const n=l.mode,i=l.series[e],o=2==n?l._data[e]:l._data,s=l.scales,r=l.bbox;let u=o[0],a=2==n?o[1]:o[e],f=2==n?s[i.facets[0].scale]:s[l.series[0].scale],c=2==n?s[i.facets[1].scale]:s[i.scale],h=r.left,d=r.top,p=r.width,m=r.height,g=l.valToPosH,x=l.valToPosV;return 0==f.ori?t(i,u,a,f,c,g,x,h,d,p,m,kt,Mt,Tt,zt,Pt):t(i,u,a,f,c,x,g,d,h,m,p,yt,St,Et,Dt,At)}function mt(l,e){let t=0,n=0,i=Q(l.bands,Fl);for(let l=0;i.length>l;l++){let o=i[l];o.series[0]==e?t=o.dir:o.series[1]==e&&(n|=1==o.dir?1:2)}return[t,1==n?-1:2==n?1:3==n?2:0]}function gt(l,e,t,n,i){let o=l.series[e],s=l.scales[2==l.mode?o.facets[1].scale:o.scale];return-1==i?s.min:1==i?s.max:3==s.distr?1==s.dir?s.min:s.max:0}function xt(l,e,t,n,i,o){return pt(l,e,((l,e,s,r,u,a,f,c,h,d,p)=>{let m=l.pxRound;const g=0==r.ori?Mt:St;let x,w;1==r.dir*(0==r.ori?1:-1)?(x=t,w=n):(x=n,w=t);let _=m(a(e[x],r,d,c)),b=m(f(s[x],u,p,h)),v=m(a(e[w],r,d,c)),k=m(f(1==o?u.max:u.min,u,p,h)),y=new Path2D(i);return g(y,v,k),g(y,_,k),g(y,_,b),y}))}function wt(l,e,t,n,i,o){let s=null;if(l.length>0){s=new Path2D;const r=0==e?Tt:Et;let u=t;for(let e=0;l.length>e;e++){let t=l[e];if(t[1]>t[0]){let l=t[0]-u;l>0&&r(s,u,n,l,n+o),u=t[1]}}let a=t+i-u,f=10;a>0&&r(s,u,n-f/2,a,n+o+f)}return s}function _t(l,e,t,n,i,o,s){let r=[],u=l.length;for(let a=1==i?t:n;a>=t&&n>=a;a+=i)if(null===e[a]){let f=a,c=a;if(1==i)for(;++a<=n&&null===e[a];)c=a;else for(;--a>=t&&null===e[a];)c=a;let h=o(l[f]),d=c==f?h:o(l[c]),p=f-i;h=s>0||0>p||p>=u?h:o(l[p]);let m=c+i;d=0>s||0>m||m>=u?d:o(l[m]),h>d||r.push([h,d])}return r}function bt(l){return 0==l?vl:1==l?rl:e=>zl(e,l)}function vt(l){let e=0==l?kt:yt,t=0==l?(l,e,t,n,i,o)=>{l.arcTo(e,t,n,i,o)}:(l,e,t,n,i,o)=>{l.arcTo(t,e,i,n,o)},n=0==l?(l,e,t,n,i)=>{l.rect(e,t,n,i)}:(l,e,t,n,i)=>{l.rect(t,e,i,n)};return(l,i,o,s,r,u=0,a=0)=>{0==u&&0==a?n(l,i,o,s,r):(u=al(u,s/2,r/2),a=al(a,s/2,r/2),e(l,i+u,o),t(l,i+s,o,i+s,o+r,u),t(l,i+s,o+r,i,o+r,a),t(l,i,o+r,i,o,a),t(l,i,o,i+s,o,u),l.closePath())}}const kt=(l,e,t)=>{l.moveTo(e,t)},yt=(l,e,t)=>{l.moveTo(t,e)},Mt=(l,e,t)=>{l.lineTo(e,t)},St=(l,e,t)=>{l.lineTo(t,e)},Tt=vt(0),Et=vt(1),zt=(l,e,t,n,i,o)=>{l.arc(e,t,n,i,o)},Dt=(l,e,t,n,i,o)=>{l.arc(t,e,n,i,o)},Pt=(l,e,t,n,i,o,s)=>{l.bezierCurveTo(e,t,n,i,o,s)},At=(l,e,t,n,i,o,s)=>{l.bezierCurveTo(t,e,i,n,s,o)};function Wt(){return(l,e,t,n,i)=>pt(l,e,((e,o,s,r,u,a,f,c,h,d,p)=>{let m,g,{pxRound:x,points:w}=e;0==r.ori?(m=kt,g=zt):(m=yt,g=Dt);const _=Al(w.width*y,3);let b=(w.size-w.width)/2*y,v=Al(2*b,3),k=new Path2D,M=new Path2D,{left:S,top:T,width:E,height:z}=l.bbox;Tt(M,S-v,T-v,E+2*v,z+2*v);const D=l=>{if(null!=s[l]){let e=x(a(o[l],r,d,c)),t=x(f(s[l],u,p,h));m(k,e+b,t),g(k,e,t,b,0,2*il)}};if(i)i.forEach(D);else for(let l=t;n>=l;l++)D(l);return{stroke:_>0?k:null,fill:k,clip:M,flags:3}}))}function Yt(l){return(e,t,n,i,o,s)=>{n!=i&&(o!=n&&s!=n&&l(e,t,n),o!=i&&s!=i&&l(e,t,i),l(e,t,s))}}const Ct=Yt(Mt),Ht=Yt(St);function Ft(l){const e=Q(l?.alignGaps,0);return(l,t,n,i)=>pt(l,t,((o,s,r,u,a,f,c,h,d,p,m)=>{[n,i]=U(r,n,i);let g,x,w=o.pxRound,_=l=>w(f(l,u,p,h)),b=l=>w(c(l,a,m,d));0==u.ori?(g=Mt,x=Ct):(g=St,x=Ht);const v=u.dir*(0==u.ori?1:-1),k={stroke:new Path2D,fill:null,clip:null,band:null,gaps:null,flags:1},y=k.stroke;let M=!1;if(i-n<4*p)for(let l=1==v?n:i;l>=n&&i>=l;l+=v){let e=r[l];null===e?M=!0:null!=e&&g(y,_(s[l]),b(e))}else{let e,t,o,a=e=>l.posToVal(e,u.key,!0),f=null,c=null,h=_(s[1==v?n:i]),d=_(s[n]),p=_(s[i]),m=a(1==v?d+1:p-1);for(let l=1==v?n:i;l>=n&&i>=l;l+=v){let n=s[l],i=(1==v?m>n:n>m)?h:_(n),o=r[l];i==h?null!=o?(t=o,null==f?(g(y,i,b(t)),e=f=c=t):f>t?f=t:t>c&&(c=t)):null===o&&(M=!0):(null!=f&&x(y,h,b(f),b(c),b(e),b(t)),null!=o?(t=o,g(y,i,b(t)),f=c=e=t):(f=c=null,null===o&&(M=!0)),h=i,m=a(h+v))}null!=f&&f!=c&&o!=h&&x(y,h,b(f),b(c),b(e),b(t))}let[S,T]=mt(l,t);if(null!=o.fill||0!=S){let e=k.fill=new Path2D(y),r=b(o.fillTo(l,t,o.min,o.max,S)),u=_(s[n]),a=_(s[i]);-1==v&&([a,u]=[u,a]),g(e,a,r),g(e,u,r)}if(!o.spanGaps){let a=[];M&&a.push(..._t(s,r,n,i,v,_,e)),k.gaps=a=o.gaps(l,t,n,i,a),k.clip=wt(a,u.ori,h,d,p,m)}return 0!=T&&(k.band=2==T?[xt(l,t,n,i,y,-1),xt(l,t,n,i,y,1)]:xt(l,t,n,i,y,T)),k}))}function Rt(l,e,t,n,i,o,s=gl){if(l.length>1){let r=null;for(let u=0,a=1/0;l.length>u;u++)if(void 0!==e[u]){if(null!=r){let e=ol(l[u]-l[r]);a>e&&(a=e,s=ol(t(l[u],n,i,o)-t(l[r],n,i,o)))}r=u}}return s}function Gt(l,e,t,n,i){const o=l.length;if(2>o)return null;const s=new Path2D;if(t(s,l[0],e[0]),2==o)n(s,l[1],e[1]);else{let t=Array(o),n=Array(o-1),r=Array(o-1),u=Array(o-1);for(let t=0;o-1>t;t++)r[t]=e[t+1]-e[t],u[t]=l[t+1]-l[t],n[t]=r[t]/u[t];t[0]=n[0];for(let l=1;o-1>l;l++)0===n[l]||0===n[l-1]||n[l-1]>0!=n[l]>0?t[l]=0:(t[l]=3*(u[l-1]+u[l])/((2*u[l]+u[l-1])/n[l-1]+(u[l]+2*u[l-1])/n[l]),isFinite(t[l])||(t[l]=0));t[o-1]=n[o-2];for(let n=0;o-1>n;n++)i(s,l[n]+u[n]/3,e[n]+t[n]*u[n]/3,l[n+1]-u[n]/3,e[n+1]-t[n+1]*u[n]/3,l[n+1],e[n+1])}return s}const It=new Set;function Lt(){for(let l of It)l.syncRect(!0)}_&&(G("resize",v,Lt),G("scroll",v,Lt,!0),G(x,v,(()=>{en.pxRatio=y})));const Ot=Ft(),Nt=Wt();function jt(l,e,t,n){return(n?[l[0],l[1]].concat(l.slice(2)):[l[0]].concat(l.slice(1))).map(((l,n)=>Ut(l,n,e,t)))}function Ut(l,e,t,n){return Bl({},0==e?t:n,l)}function Vt(l,e,t){return null==e?Rl:[e,t]}const Bt=Vt;function $t(l,e,t){return null==e?Rl:Z(e,t,J,!0)}function Jt(l,e,t,n){return null==e?Rl:B(e,t,l.scales[n].log,!1)}const qt=Jt;function Kt(l,e,t,n){return null==e?Rl:$(e,t,l.scales[n].log,!1)}const Xt=Kt;function Zt(l,e,t,n,i){let o=fl(xl(l),xl(e)),s=e-l,r=L(i/n*s,t);do{let l=t[r],e=n*l/s;if(e>=i&&17>=o+(5>l?Wl.get(l):0))return[l,e]}while(++r<t.length);return[0,0]}function Qt(l){let e,t;return[l=l.replace(/(\d+)px/,((l,n)=>(e=rl((t=+n)*y))+"px")),e,t]}function ln(l){l.show&&[l.font,l.labelFont].forEach((l=>{let e=Al(l[2]*y,1);l[0]=l[0].replace(/[0-9.]+px/,e+"px"),l[1]=e}))}function en(u,g,_){const k={mode:Q(u.mode,1)},M=k.mode;function P(l,e,t,n){let i=e.valToPct(l);return n+t*(-1==e.dir?1-i:i)}function W(l,e,t,n){let i=e.valToPct(l);return n+t*(-1==e.dir?i:1-i)}function C(l,e,t,n){return 0==e.ori?P(l,e,t,n):W(l,e,t,n)}k.valToPosH=P,k.valToPosV=W;let F=!1;k.status=0;const R=k.root=D("uplot");null!=u.id&&(R.id=u.id),S(R,u.class),u.title&&(D("u-title",R).textContent=u.title);const O=z("canvas"),K=k.ctx=O.getContext("2d"),X=D("u-wrap",R);G("click",X,(l=>{l.target===el&&(Nn!=Gn||jn!=In)&&Zn.click(k,l)}),!0);const ll=k.under=D("u-under",X);X.appendChild(O);const el=k.over=D("u-over",X),tl=+Q((u=Vl(u)).pxAlign,1),sl=bt(tl);(u.plugins||[]).forEach((l=>{l.opts&&(u=l.opts(k,u)||u)}));const hl=u.ms||.001,pl=k.series=1==M?jt(u.series||[],Ve,ut,!1):function(l,e){return l.map(((l,t)=>0==t?{}:Bl({},e,l)))}(u.series||[null],rt),xl=k.axes=jt(u.axes||[],Ue,it,!0),vl=k.scales={},Tl=k.bands=u.bands||[];Tl.forEach((l=>{l.fill=bl(l.fill||null),l.dir=Q(l.dir,-1)}));const El=2==M?pl[1].facets[0].scale:pl[0].scale,Dl={axes:function(){for(let l=0;xl.length>l;l++){let e=xl[l];if(!e.show||!e._show)continue;let t,n,u=e.side,a=u%2,f=e.stroke(k,l),c=0==u||3==u?-1:1,[h,d]=e._found;if(null!=e.label){let s=rl((e._lpos+e.labelGap*c)*y);_n(e.labelFont[0],f,"center",2==u?i:o),K.save(),1==a?(t=n=0,K.translate(s,rl(lt+st/2)),K.rotate((3==u?-il:il)/2)):(t=rl(Qe+ot/2),n=s);let r=_l(e.label)?e.label(k,l,h,d):e.label;K.fillText(r,t,n),K.restore()}if(0==d)continue;let p=vl[e.scale],m=0==a?ot:st,g=0==a?Qe:lt,x=e._splits,w=2==p.distr?x.map((l=>pn[l])):x,_=2==p.distr?pn[x[1]]-pn[x[0]]:h,b=e.ticks,v=e.border,M=b.show?b.size:0,S=rl(M*y),T=rl((2==e.alignTo?e._size-M-e.gap:e.gap)*y),E=e._rotate*-il/180,z=sl(e._pos*y),D=z+(S+T)*c;n=0==a?D:0,t=1==a?D:0,_n(e.font[0],f,1==e.align?s:2==e.align?r:E>0?s:0>E?r:0==a?"center":3==u?r:s,E||1==a?"middle":2==u?i:o);let P=e.font[1]*e.lineGap,A=x.map((l=>sl(C(l,p,m,g)))),W=e._values;for(let l=0;W.length>l;l++){let e=W[l];if(null!=e){0==a?t=A[l]:n=A[l],e=""+e;let i=-1==e.indexOf("\n")?[e]:e.split(/\n/gm);for(let l=0;i.length>l;l++){let e=i[l];E?(K.save(),K.translate(t,n+l*P),K.rotate(E),K.fillText(e,0,0),K.restore()):K.fillText(e,t,n+l*P)}}}b.show&&zn(A,b.filter(k,w,l,d,_),a,u,z,S,Al(b.width*y,3),b.stroke(k,l),b.dash,b.cap);let Y=e.grid;Y.show&&zn(A,Y.filter(k,w,l,d,_),a,0==a?2:1,0==a?lt:Qe,0==a?st:ot,Al(Y.width*y,3),Y.stroke(k,l),Y.dash,Y.cap),v.show&&zn([z],[1],0==a?1:0,0==a?1:2,1==a?lt:Qe,1==a?st:ot,Al(v.width*y,3),v.stroke(k,l),v.dash,v.cap)}Ci("drawAxes")},series:function(){if(Gt>0){let l=pl.some((l=>l._focus))&&dn!=Tt.alpha;l&&(K.globalAlpha=dn=Tt.alpha),pl.forEach(((l,e)=>{if(e>0&&l.show&&(kn(e,!1),kn(e,!0),null==l._paths)){let t=dn;dn!=l.alpha&&(K.globalAlpha=dn=l.alpha);let n=2==M?[0,g[e][0].length-1]:function(l){let e=wl(Lt-1,0,Gt-1),t=wl(en+1,0,Gt-1);for(;null==l[e]&&e>0;)e--;for(;null==l[t]&&Gt-1>t;)t++;return[e,t]}(g[e]);l._paths=l.paths(k,e,n[0],n[1]),dn!=t&&(K.globalAlpha=dn=t)}})),pl.forEach(((l,e)=>{if(e>0&&l.show){let t=dn;dn!=l.alpha&&(K.globalAlpha=dn=l.alpha),null!=l._paths&&yn(e,!1);{let t=null!=l._paths?l._paths.gaps:null,n=l.points.show(k,e,Lt,en,t),i=l.points.filter(k,e,n,t);(n||i)&&(l.points._paths=l.points.paths(k,e,Lt,en,i),yn(e,!0))}dn!=t&&(K.globalAlpha=dn=t),Ci("drawSeries",e)}})),l&&(K.globalAlpha=dn=1)}}},Pl=(u.drawOrder||["axes","series"]).map((l=>Dl[l]));function Cl(l){const e=3==l.distr?e=>dl(e>0?e:l.clamp(k,e,l.min,l.max,l.key)):4==l.distr?e=>ml(e,l.asinh):100==l.distr?e=>l.fwd(e):l=>l;return t=>{let n=e(t),{_min:i,_max:o}=l;return(n-i)/(o-i)}}function Il(l){let e=vl[l];if(null==e){let t=(u.scales||Hl)[l]||Hl;if(null!=t.from){Il(t.from);let e=Bl({},vl[t.from],t,{key:l});e.valToPct=Cl(e),vl[l]=e}else{e=vl[l]=Bl({},l==El?ft:ct,t),e.key=l;let n=e.time,i=e.range,o=Gl(i);if((l!=El||2==M&&!n)&&(!o||null!=i[0]&&null!=i[1]||(i={min:null==i[0]?q:{mode:1,hard:i[0],soft:i[0]},max:null==i[1]?q:{mode:1,hard:i[1],soft:i[1]}},o=!1),!o&&Ol(i))){let l=i;i=(e,t,n)=>null==t?Rl:Z(t,n,l)}e.range=bl(i||(n?Bt:l==El?3==e.distr?qt:4==e.distr?Xt:Vt:3==e.distr?Jt:4==e.distr?Kt:$t)),e.auto=bl(!o&&e.auto),e.clamp=bl(e.clamp||at),e._min=e._max=null,e.valToPct=Cl(e)}}}Il("x"),Il("y"),1==M&&pl.forEach((l=>{Il(l.scale)})),xl.forEach((l=>{Il(l.scale)}));for(let l in u.scales)Il(l);const jl=vl[El],Ul=jl.distr;let $l,ql;0==jl.ori?(S(R,"u-hz"),$l=P,ql=W):(S(R,"u-vt"),$l=W,ql=P);const Kl={};for(let l in vl){let e=vl[l];null==e.min&&null==e.max||(Kl[l]={min:e.min,max:e.max},e.min=e.max=null)}const Xl=u.tzDate||(l=>new Date(rl(l/hl))),Zl=u.fmtDate||ne,Ql=1==hl?Me(Xl):Ee(Xl),le=De(Xl,ze(1==hl?ye:Te,Zl)),ee=We(Xl,Ae("{YYYY}-{MM}-{DD} {h}:{mm}{aa}",Zl)),te=[],ie=k.legend=Bl({},Ye,u.legend),oe=k.cursor=Bl({},Re,{drag:{y:2==M}},u.cursor),se=ie.show,re=oe.show,ue=ie.markers;let ce,he,de;ie.idxs=te,ue.width=bl(ue.width),ue.dash=bl(ue.dash),ue.stroke=bl(ue.stroke),ue.fill=bl(ue.fill);let pe,me=[],ge=[],xe=!1,we={};if(ie.live){const l=pl[1]?pl[1].values:null;xe=null!=l,pe=xe?l(k,1,0):{_:0};for(let l in pe)we[l]=w}if(se)if(ce=z("table","u-legend",R),de=z("tbody",null,ce),ie.mount(k,ce),xe){he=z("thead",null,ce,de);let l=z("tr",null,he);for(var _e in z("th",null,l),pe)z("th",e,l).textContent=_e}else S(ce,"u-inline"),ie.live&&S(ce,"u-live");const be={show:!0},ve={show:!1},Pe=new Map;function Ce(l,e,t,n=!0){const i=Pe.get(e)||{},o=oe.bind[l](k,e,t,n);o&&(G(l,e,i[l]=o),Pe.set(e,i))}function He(l,e){const t=Pe.get(e)||{};for(let n in t)null!=l&&n!=l||(I(n,e,t[n]),delete t[n]);null==l&&Pe.delete(e)}let Fe=0,Ge=0,Ie=0,Le=0,Oe=0,Ne=0,je=Oe,Ke=Ne,Xe=Ie,Ze=Le,Qe=0,lt=0,ot=0,st=0;k.bbox={};let ht=!1,pt=!1,mt=!1,xt=!1,wt=!1,_t=!1;function vt(l,e,t){(t||l!=k.width||e!=k.height)&&kt(l,e),An(!1),mt=!0,pt=!0,Jn()}function kt(l,e){k.width=Fe=Ie=l,k.height=Ge=Le=e,Oe=Ne=0,function(){let l=!1,e=!1,t=!1,n=!1;xl.forEach((i=>{if(i.show&&i._show){let{side:o,_size:s}=i,r=s+(null!=i.label?i.labelSize:0);r>0&&(o%2?(Ie-=r,3==o?(Oe+=r,n=!0):t=!0):(Le-=r,0==o?(Ne+=r,l=!0):e=!0))}})),Ct[0]=l,Ct[1]=t,Ct[2]=e,Ct[3]=n,Ie-=Rt[1]+Rt[3],Oe+=Rt[3],Le-=Rt[2]+Rt[0],Ne+=Rt[0]}(),function(){let l=Oe+Ie,e=Ne+Le,t=Oe,n=Ne;function i(i,o){switch(i){case 1:return l+=o,l-o;case 2:return e+=o,e-o;case 3:return t-=o,t+o;case 0:return n-=o,n+o}}xl.forEach((l=>{if(l.show&&l._show){let e=l.side;l._pos=i(e,l._size),null!=l.label&&(l._lpos=i(e,l.labelSize))}}))}();let t=k.bbox;Qe=t.left=zl(Oe*y,.5),lt=t.top=zl(Ne*y,.5),ot=t.width=zl(Ie*y,.5),st=t.height=zl(Le*y,.5)}const yt=3;if(k.setSize=function({width:l,height:e}){vt(l,e)},null==oe.dataIdx){let l=oe.hover,e=l.skip=new Set(l.skip??[]);e.add(void 0);let t=l.prox=bl(l.prox),n=l.bias??=0;oe.dataIdx=(l,i,o,s)=>{if(0==i)return o;let r=o,u=t(l,i,o,s)??gl,a=u>=0&&gl>u,f=0==jl.ori?Ie:Le,c=oe.left,h=g[0],d=g[i];if(e.has(d[o])){r=null;let l,t=null,i=null;if(0==n||-1==n)for(l=o;null==t&&l-- >0;)e.has(d[l])||(t=l);if(0==n||1==n)for(l=o;null==i&&l++<d.length;)e.has(d[l])||(i=l);if(null!=t||null!=i)if(a){let l=c-(null==t?-1/0:$l(h[t],jl,f,0)),e=(null==i?1/0:$l(h[i],jl,f,0))-c;l>e?e>u||(r=i):l>u||(r=t)}else r=null==i?t:null==t||o-t>i-o?i:t}else a&&ol(c-$l(h[o],jl,f,0))>u&&(r=null);return r}}const Mt=l=>{oe.event=l};oe.idxs=te,oe._lock=!1;let St=oe.points;St.show=bl(St.show),St.size=bl(St.size),St.stroke=bl(St.stroke),St.width=bl(St.width),St.fill=bl(St.fill);const Tt=k.focus=Bl({},u.focus||{alpha:.3},oe.focus),Et=Tt.prox>=0,zt=Et&&St.one;let Dt=[],Pt=[],At=[];function Wt(l,e){let t=St.show(k,e);if(t instanceof HTMLElement)return S(t,"u-cursor-pt"),S(t,l.class),A(t,-10,-10,Ie,Le),el.insertBefore(t,Dt[e]),t}function Yt(t,n){if(1==M||n>0){let l=1==M&&vl[t.scale].time,e=t.value;t.value=l?Ll(e)?We(Xl,Ae(e,Zl)):e||ee:e||nt,t.label=t.label||(l?"Time":"Value")}if(zt||n>0){t.width=null==t.width?1:t.width,t.paths=t.paths||Ot||yl,t.fillTo=bl(t.fillTo||gt),t.pxAlign=+Q(t.pxAlign,tl),t.pxRound=bt(t.pxAlign),t.stroke=bl(t.stroke||null),t.fill=bl(t.fill||null),t._stroke=t._fill=t._paths=t._focus=null;let l=function(l){return Al(1*(3+2*(l||1)),3)}(fl(1,t.width)),e=t.points=Bl({},{size:l,width:fl(1,.2*l),stroke:t.stroke,space:2*l,paths:Nt,_stroke:null,_fill:null},t.points);e.show=bl(e.show),e.filter=bl(e.filter),e.fill=bl(e.fill),e.stroke=bl(e.stroke),e.paths=bl(e.paths),e.pxAlign=t.pxAlign}if(se){let i=function(t,n){if(0==n&&(xe||!ie.live||2==M))return Rl;let i=[],o=z("tr","u-series",de,de.childNodes[n]);S(o,t.class),t.show||S(o,l);let s=z("th",null,o);if(ue.show){let l=D("u-marker",s);if(n>0){let e=ue.width(k,n);e&&(l.style.border=e+"px "+ue.dash(k,n)+" "+ue.stroke(k,n)),l.style.background=ue.fill(k,n)}}let r=D(e,s);for(var u in t.label instanceof HTMLElement?r.appendChild(t.label):r.textContent=t.label,n>0&&(ue.show||(r.style.color=t.width>0?ue.stroke(k,n):ue.fill(k,n)),Ce("click",s,(l=>{if(oe._lock)return;Mt(l);let e=pl.indexOf(t);if((l.ctrlKey||l.metaKey)!=ie.isolate){let l=pl.some(((l,t)=>t>0&&t!=e&&l.show));pl.forEach(((t,n)=>{n>0&&oi(n,l?n==e?be:ve:be,!0,Fi.setSeries)}))}else oi(e,{show:!t.show},!0,Fi.setSeries)}),!1),Et&&Ce(d,s,(l=>{oe._lock||(Mt(l),oi(pl.indexOf(t),ai,!0,Fi.setSeries))}),!1)),pe){let l=z("td","u-value",o);l.textContent="--",i.push(l)}return[o,i]}(t,n);me.splice(n,0,i[0]),ge.splice(n,0,i[1]),ie.values.push(null)}if(re){te.splice(n,0,null);let l=null;zt?0==n&&(l=Wt(t,n)):n>0&&(l=Wt(t,n)),Dt.splice(n,0,l),Pt.splice(n,0,0),At.splice(n,0,0)}Ci("addSeries",n)}k.addSeries=function(l,e){e=null==e?pl.length:e,l=1==M?Ut(l,e,Ve,ut):Ut(l,e,{},rt),pl.splice(e,0,l),Yt(pl[e],e)},k.delSeries=function(l){if(pl.splice(l,1),se){ie.values.splice(l,1),ge.splice(l,1);let e=me.splice(l,1)[0];He(null,e.firstChild),e.remove()}re&&(te.splice(l,1),Dt.splice(l,1)[0].remove(),Pt.splice(l,1),At.splice(l,1)),Ci("delSeries",l)};const Ct=[!1,!1,!1,!1];function Ht(l,e,t){let[n,i,o,s]=t,r=e%2,u=0;return 0==r&&(s||i)&&(u=0==e&&!n||2==e&&!o?rl(Ue.size/3):0),1==r&&(n||o)&&(u=1==e&&!i||3==e&&!s?rl(it.size/2):0),u}const Ft=k.padding=(u.padding||[Ht,Ht,Ht,Ht]).map((l=>bl(Q(l,Ht)))),Rt=k._padding=Ft.map(((l,e)=>l(k,e,Ct,0)));let Gt,Lt=null,en=null;const tn=1==M?pl[0].idxs:null;let nn,on,sn,rn,un,an,fn,cn,hn,dn,pn=null,mn=!1;function gn(l,e){if(k.data=k._data=g=null==l?[]:l,2==M){Gt=0;for(let l=1;pl.length>l;l++)Gt+=g[l][0].length}else{0==g.length&&(k.data=k._data=g=[[]]),pn=g[0],Gt=pn.length;let l=g;if(2==Ul){l=g.slice();let e=l[0]=Array(Gt);for(let l=0;Gt>l;l++)e[l]=l}k._data=g=l}if(An(!0),Ci("setData"),2==Ul&&(mt=!0),!1!==e){let l=jl;l.auto(k,mn)?xn():ii(El,l.min,l.max),xt=xt||oe.left>=0,_t=!0,Jn()}}function xn(){let l,e;mn=!0,1==M&&(Gt>0?(Lt=tn[0]=0,en=tn[1]=Gt-1,l=g[0][Lt],e=g[0][en],2==Ul?(l=Lt,e=en):l==e&&(3==Ul?[l,e]=B(l,l,jl.log,!1):4==Ul?[l,e]=$(l,l,jl.log,!1):jl.time?e=l+rl(86400/hl):[l,e]=Z(l,e,J,!0))):(Lt=tn[0]=l=null,en=tn[1]=e=null)),ii(El,l,e)}function wn(l,e,t,n,i,o){l??=a,t??=Fl,n??="butt",i??=a,o??="round",l!=nn&&(K.strokeStyle=nn=l),i!=on&&(K.fillStyle=on=i),e!=sn&&(K.lineWidth=sn=e),o!=un&&(K.lineJoin=un=o),n!=an&&(K.lineCap=an=n),t!=rn&&K.setLineDash(rn=t)}function _n(l,e,t,n){e!=on&&(K.fillStyle=on=e),l!=fn&&(K.font=fn=l),t!=cn&&(K.textAlign=cn=t),n!=hn&&(K.textBaseline=hn=n)}function bn(l,e,t,n,i=0){if(n.length>0&&l.auto(k,mn)&&(null==e||null==e.min)){let e=Q(Lt,0),o=Q(en,n.length-1),s=null==t.min?function(l,e,t,n=0,i=!1){let o=i?V:U,s=i?j:N;[e,t]=o(l,e,t);let r=l[e],u=l[e];if(e>-1)if(1==n)r=l[e],u=l[t];else if(-1==n)r=l[t],u=l[e];else for(let n=e;t>=n;n++){let e=l[n];s(e)&&(r>e?r=e:e>u&&(u=e))}return[r??gl,u??-gl]}(n,e,o,i,3==l.distr):[t.min,t.max];l.min=al(l.min,t.min=s[0]),l.max=fl(l.max,t.max=s[1])}}k.setData=gn;const vn={min:null,max:null};function kn(l,e){let t=e?pl[l].points:pl[l];t._stroke=t.stroke(k,l),t._fill=t.fill(k,l)}function yn(l,e){let t=e?pl[l].points:pl[l],{stroke:n,fill:i,clip:o,flags:s,_stroke:r=t._stroke,_fill:u=t._fill,_width:a=t.width}=t._paths;a=Al(a*y,3);let f=null,c=a%2/2;e&&null==u&&(u=a>0?"#fff":r);let h=1==t.pxAlign&&c>0;if(h&&K.translate(c,c),!e){let l=Qe-a/2,e=lt-a/2,t=ot+a,n=st+a;f=new Path2D,f.rect(l,e,t,n)}e?Sn(r,a,t.dash,t.cap,u,n,i,s,o):function(l,e,t,n,i,o,s,r,u,a,f){let c=!1;0!=u&&Tl.forEach(((h,d)=>{if(h.series[0]==l){let l,p=pl[h.series[1]],m=g[h.series[1]],x=(p._paths||Hl).band;Gl(x)&&(x=1==h.dir?x[0]:x[1]);let w=null;p.show&&x&&function(l,e,t){for(e=Q(e,0),t=Q(t,l.length-1);t>=e;){if(null!=l[e])return!0;e++}return!1}(m,Lt,en)?(w=h.fill(k,d)||o,l=p._paths.clip):x=null,Sn(e,t,n,i,w,s,r,u,a,f,l,x),c=!0}})),c||Sn(e,t,n,i,o,s,r,u,a,f)}(l,r,a,t.dash,t.cap,u,n,i,s,f,o),h&&K.translate(-c,-c)}const Mn=3;function Sn(l,e,t,n,i,o,s,r,u,a,f,c){wn(l,e,t,n,i),(u||a||c)&&(K.save(),u&&K.clip(u),a&&K.clip(a)),c?(r&Mn)==Mn?(K.clip(c),f&&K.clip(f),En(i,s),Tn(l,o,e)):2&r?(En(i,s),K.clip(c),Tn(l,o,e)):1&r&&(K.save(),K.clip(c),f&&K.clip(f),En(i,s),K.restore(),Tn(l,o,e)):(En(i,s),Tn(l,o,e)),(u||a||c)&&K.restore()}function Tn(l,e,t){t>0&&(e instanceof Map?e.forEach(((l,e)=>{K.strokeStyle=nn=e,K.stroke(l)})):null!=e&&l&&K.stroke(e))}function En(l,e){e instanceof Map?e.forEach(((l,e)=>{K.fillStyle=on=e,K.fill(l)})):null!=e&&l&&K.fill(e)}function zn(l,e,t,n,i,o,s,r,u,a){let f=s%2/2;1==tl&&K.translate(f,f),wn(r,s,u,a,r),K.beginPath();let c,h,d,p,m=i+(0==n||3==n?-o:o);0==t?(h=i,p=m):(c=i,d=m);for(let n=0;l.length>n;n++)null!=e[n]&&(0==t?c=d=l[n]:h=p=l[n],K.moveTo(c,h),K.lineTo(d,p));K.stroke(),1==tl&&K.translate(-f,-f)}function Dn(l){let e=!0;return xl.forEach(((t,n)=>{if(!t.show)return;let i=vl[t.scale];if(null==i.min)return void(t._show&&(e=!1,t._show=!1,An(!1)));t._show||(e=!1,t._show=!0,An(!1));let o=t.side,s=o%2,{min:r,max:u}=i,[a,f]=function(l,e,t,n){let i,o=xl[l];if(n>0){let s=o._space=o.space(k,l,e,t,n);i=Zt(e,t,o._incrs=o.incrs(k,l,e,t,n,s),n,s)}else i=[0,0];return o._found=i}(n,r,u,0==s?Ie:Le);if(0==f)return;let c=t._splits=t.splits(k,n,r,u,a,f,2==i.distr),h=2==i.distr?c.map((l=>pn[l])):c,d=2==i.distr?pn[c[1]]-pn[c[0]]:a,p=t._values=t.values(k,t.filter(k,h,n,f,d),n,f,d);t._rotate=2==o?t.rotate(k,p,n,f):0;let m=t._size;t._size=ul(t.size(k,p,n,l)),null!=m&&t._size!=m&&(e=!1)})),e}function Pn(l){let e=!0;return Ft.forEach(((t,n)=>{let i=t(k,n,Ct,l);i!=Rt[n]&&(e=!1),Rt[n]=i})),e}function An(l){pl.forEach(((e,t)=>{t>0&&(e._paths=null,l&&(1==M?(e.min=null,e.max=null):e.facets.forEach((l=>{l.min=null,l.max=null}))))}))}let Wn,Yn,Cn,Hn,Fn,Rn,Gn,In,Ln,On,Nn,jn,Un=!1,Vn=!1,Bn=[];function $n(){Vn=!1;for(let l=0;Bn.length>l;l++)Ci(...Bn[l]);Bn.length=0}function Jn(){Un||(Jl(qn),Un=!0)}function qn(){if(ht&&(function(){for(let l in vl){let e=vl[l];null==Kl[l]&&(null==e.min||null!=Kl[El]&&e.auto(k,mn))&&(Kl[l]=vn)}for(let l in vl){let e=vl[l];null==Kl[l]&&null!=e.from&&null!=Kl[e.from]&&(Kl[l]=vn)}null!=Kl[El]&&An(!0);let l={};for(let e in Kl){let t=Kl[e];if(null!=t){let n=l[e]=Vl(vl[e],Nl);if(null!=t.min)Bl(n,t);else if(e!=El||2==M)if(0==Gt&&null==n.from){let l=n.range(k,null,null,e);n.min=l[0],n.max=l[1]}else n.min=gl,n.max=-gl}}if(Gt>0){pl.forEach(((e,t)=>{if(1==M){let n=e.scale,i=Kl[n];if(null==i)return;let o=l[n];if(0==t){let l=o.range(k,o.min,o.max,n);o.min=l[0],o.max=l[1],Lt=L(o.min,g[0]),en=L(o.max,g[0]),en-Lt>1&&(o.min>g[0][Lt]&&Lt++,g[0][en]>o.max&&en--),e.min=pn[Lt],e.max=pn[en]}else e.show&&e.auto&&bn(o,i,e,g[t],e.sorted);e.idxs[0]=Lt,e.idxs[1]=en}else if(t>0&&e.show&&e.auto){let[n,i]=e.facets,o=n.scale,s=i.scale,[r,u]=g[t],a=l[o],f=l[s];null!=a&&bn(a,Kl[o],n,r,n.sorted),null!=f&&bn(f,Kl[s],i,u,i.sorted),e.min=i.min,e.max=i.max}}));for(let e in l){let t=l[e],n=Kl[e];if(null==t.from&&(null==n||null==n.min)){let l=t.range(k,t.min==gl?null:t.min,t.max==-gl?null:t.max,e);t.min=l[0],t.max=l[1]}}}for(let e in l){let t=l[e];if(null!=t.from){let n=l[t.from];if(null==n.min)t.min=t.max=null;else{let l=t.range(k,n.min,n.max,e);t.min=l[0],t.max=l[1]}}}let e={},t=!1;for(let n in l){let i=l[n],o=vl[n];if(o.min!=i.min||o.max!=i.max){o.min=i.min,o.max=i.max;let l=o.distr;o._min=3==l?dl(o.min):4==l?ml(o.min,o.asinh):100==l?o.fwd(o.min):o.min,o._max=3==l?dl(o.max):4==l?ml(o.max,o.asinh):100==l?o.fwd(o.max):o.max,e[n]=t=!0}}if(t){pl.forEach(((l,t)=>{2==M?t>0&&e.y&&(l._paths=null):e[l.scale]&&(l._paths=null)}));for(let l in e)mt=!0,Ci("setScale",l);re&&oe.left>=0&&(xt=_t=!0)}for(let l in Kl)Kl[l]=null}(),ht=!1),mt&&(function(){let l=!1,e=0;for(;!l;){e++;let t=Dn(e),n=Pn(e);l=e==yt||t&&n,l||(kt(k.width,k.height),pt=!0)}}(),mt=!1),pt){if(E(ll,s,Oe),E(ll,i,Ne),E(ll,t,Ie),E(ll,n,Le),E(el,s,Oe),E(el,i,Ne),E(el,t,Ie),E(el,n,Le),E(X,t,Fe),E(X,n,Ge),O.width=rl(Fe*y),O.height=rl(Ge*y),xl.forEach((({_el:e,_show:t,_size:n,_pos:i,side:o})=>{if(null!=e)if(t){let t=o%2==1;E(e,t?"left":"top",i-(3===o||0===o?n:0)),E(e,t?"width":"height",n),E(e,t?"top":"left",t?Ne:Oe),E(e,t?"height":"width",t?Le:Ie),T(e,l)}else S(e,l)})),nn=on=sn=un=an=fn=cn=hn=rn=null,dn=1,_i(!0),Oe!=je||Ne!=Ke||Ie!=Xe||Le!=Ze){An(!1);let l=Ie/Xe,e=Le/Ze;if(re&&!xt&&oe.left>=0){oe.left*=l,oe.top*=e,Cn&&A(Cn,rl(oe.left),0,Ie,Le),Hn&&A(Hn,0,rl(oe.top),Ie,Le);for(let t=0;Dt.length>t;t++){let n=Dt[t];null!=n&&(Pt[t]*=l,At[t]*=e,A(n,ul(Pt[t]),ul(At[t]),Ie,Le))}}if(ei.show&&!wt&&ei.left>=0&&ei.width>0){ei.left*=l,ei.width*=l,ei.top*=e,ei.height*=e;for(let l in ki)E(ti,l,ei[l])}je=Oe,Ke=Ne,Xe=Ie,Ze=Le}Ci("setSize"),pt=!1}Fe>0&&Ge>0&&(K.clearRect(0,0,O.width,O.height),Ci("drawClear"),Pl.forEach((l=>l())),Ci("draw")),ei.show&&wt&&(ni(ei),wt=!1),re&&xt&&(xi(null,!0,!1),xt=!1),ie.show&&ie.live&&_t&&(mi(),_t=!1),F||(F=!0,k.status=1,Ci("ready")),mn=!1,Un=!1}function Kn(l,e){let t=vl[l];if(null==t.from){if(0==Gt){let n=t.range(k,e.min,e.max,l);e.min=n[0],e.max=n[1]}if(e.min>e.max){let l=e.min;e.min=e.max,e.max=l}if(Gt>1&&null!=e.min&&null!=e.max&&1e-16>e.max-e.min)return;l==El&&2==t.distr&&Gt>0&&(e.min=L(e.min,g[0]),e.max=L(e.max,g[0]),e.min==e.max&&e.max++),Kl[l]=e,ht=!0,Jn()}}k.batch=function(l,e=!1){Un=!0,Vn=e,l(k),qn(),e&&Bn.length>0&&queueMicrotask($n)},k.redraw=(l,e)=>{mt=e||!1,!1!==l?ii(El,jl.min,jl.max):Jn()},k.setScale=Kn;let Xn=!1;const Zn=oe.drag;let Qn=Zn.x,li=Zn.y;re&&(oe.x&&(Wn=D("u-cursor-x",el)),oe.y&&(Yn=D("u-cursor-y",el)),0==jl.ori?(Cn=Wn,Hn=Yn):(Cn=Yn,Hn=Wn),Nn=oe.left,jn=oe.top);const ei=k.select=Bl({show:!0,over:!0,left:0,width:0,top:0,height:0},u.select),ti=ei.show?D("u-select",ei.over?el:ll):null;function ni(l,e){if(ei.show){for(let e in l)ei[e]=l[e],e in ki&&E(ti,e,l[e]);!1!==e&&Ci("setSelect")}}function ii(l,e,t){Kn(l,{min:e,max:t})}function oi(e,t,n,i){null!=t.focus&&function(l){if(l!=ui){let e=null==l,t=1!=Tt.alpha;pl.forEach(((n,i)=>{if(1==M||i>0){let o=e||0==i||i==l;n._focus=e?null:o,t&&function(l,e){pl[l].alpha=e,re&&null!=Dt[l]&&(Dt[l].style.opacity=e),se&&me[l]&&(me[l].style.opacity=e)}(i,o?1:Tt.alpha)}})),ui=l,t&&Jn()}}(e),null!=t.show&&pl.forEach(((n,i)=>{0>=i||e!=i&&null!=e||(n.show=t.show,function(e){if(pl[e].show)se&&T(me[e],l);else if(se&&S(me[e],l),re){let l=zt?Dt[0]:Dt[e];null!=l&&A(l,-10,-10,Ie,Le)}}(i),2==M?(ii(n.facets[0].scale,null,null),ii(n.facets[1].scale,null,null)):ii(n.scale,null,null),Jn())})),!1!==n&&Ci("setSeries",e,t),i&&Ii("setSeries",k,e,t)}let si,ri,ui;k.setSelect=ni,k.setSeries=oi,k.addBand=function(l,e){l.fill=bl(l.fill||null),l.dir=Q(l.dir,-1),Tl.splice(e=null==e?Tl.length:e,0,l)},k.setBand=function(l,e){Bl(Tl[l],e)},k.delBand=function(l){null==l?Tl.length=0:Tl.splice(l,1)};const ai={focus:!0};function fi(l,e,t){let n=vl[e];t&&(l=l/y-(1==n.ori?Ne:Oe));let i=Ie;1==n.ori&&(i=Le,l=i-l),-1==n.dir&&(l=i-l);let o=n._min,s=o+l/i*(n._max-o),r=n.distr;return 3==r?cl(10,s):4==r?((l,e=1)=>nl.sinh(l)*e)(s,n.asinh):100==r?n.bwd(s):s}function ci(l,e){E(ti,s,ei.left=l),E(ti,t,ei.width=e)}function hi(l,e){E(ti,i,ei.top=l),E(ti,n,ei.height=e)}se&&Et&&Ce(p,ce,(l=>{oe._lock||(Mt(l),null!=ui&&oi(null,ai,!0,Fi.setSeries))})),k.valToIdx=l=>L(l,g[0]),k.posToIdx=function(l,e){return L(fi(l,El,e),g[0],Lt,en)},k.posToVal=fi,k.valToPos=(l,e,t)=>0==vl[e].ori?P(l,vl[e],t?ot:Ie,t?Qe:0):W(l,vl[e],t?st:Le,t?lt:0),k.setCursor=(l,e,t)=>{Nn=l.left,jn=l.top,xi(null,e,t)};let di=0==jl.ori?ci:hi,pi=1==jl.ori?ci:hi;function mi(l,e){if(null!=l&&(l.idxs?l.idxs.forEach(((l,e)=>{te[e]=l})):(l=>void 0===l)(l.idx)||te.fill(l.idx),ie.idx=te[0]),se&&ie.live){for(let l=0;pl.length>l;l++)(l>0||1==M&&!xe)&&gi(l,te[l]);!function(){if(se&&ie.live)for(let l=2==M?1:0;pl.length>l;l++){if(0==l&&xe)continue;let e=ie.values[l],t=0;for(let n in e)ge[l][t++].firstChild.nodeValue=e[n]}}()}_t=!1,!1!==e&&Ci("setLegend")}function gi(l,e){let t,n=pl[l],i=0==l&&2==Ul?pn:g[l];xe?t=n.values(k,l,e)??we:(t=n.value(k,null==e?null:i[e],l,e),t=null==t?we:{_:t}),ie.values[l]=t}function xi(l,e,t){let n;Ln=Nn,On=jn,[Nn,jn]=oe.move(k,Nn,jn),oe.left=Nn,oe.top=jn,re&&(Cn&&A(Cn,rl(Nn),0,Ie,Le),Hn&&A(Hn,0,rl(jn),Ie,Le)),si=gl,ri=null;let i=0==jl.ori?Ie:Le,o=1==jl.ori?Ie:Le;if(0>Nn||0==Gt||Lt>en){n=oe.idx=null;for(let l=0;pl.length>l;l++){let e=Dt[l];null!=e&&A(e,-10,-10,Ie,Le)}Et&&oi(null,ai,!0,null==l&&Fi.setSeries),ie.live&&(te.fill(n),_t=!0)}else{let l,e,t;1==M&&(l=0==jl.ori?Nn:jn,e=fi(l,El),n=oe.idx=L(e,g[0],Lt,en),t=$l(g[0][n],jl,i,0));let s=-10,r=-10,u=0,a=0,f=!0,c="",h="";for(let l=2==M?1:0;pl.length>l;l++){let d=pl[l],p=te[l],m=null==p?null:1==M?g[l][p]:g[l][1][p],x=oe.dataIdx(k,l,n,e),w=null==x?null:1==M?g[l][x]:g[l][1][x];if(_t=_t||w!=m||x!=p,te[l]=x,l>0&&d.show){let e=null==x?-10:x==n?t:$l(1==M?g[0][x]:g[l][0][x],jl,i,0),p=null==w?-10:ql(w,1==M?vl[d.scale]:vl[d.facets[1].scale],o,0);if(Et&&null!=w){let e=1==jl.ori?Nn:jn,t=ol(Tt.dist(k,l,x,p,e));if(si>t){let n=Tt.bias;if(0!=n){let i=fi(e,d.scale),o=0>i?-1:1;o!=(0>w?-1:1)||(1==o?1==n?i>w:w>i:1==n?w>i:i>w)||(si=t,ri=l)}else si=t,ri=l}}if(_t||zt){let t,n;0==jl.ori?(t=e,n=p):(t=p,n=e);let i,o,d,m,g,x,w=!0,_=St.bbox;if(null!=_){w=!1;let e=_(k,l);d=e.left,m=e.top,i=e.width,o=e.height}else d=t,m=n,i=o=St.size(k,l);if(x=St.fill(k,l),g=St.stroke(k,l),zt)l!=ri||si>Tt.prox||(s=d,r=m,u=i,a=o,f=w,c=x,h=g);else{let e=Dt[l];null!=e&&(Pt[l]=d,At[l]=m,H(e,i,o,w),Y(e,x,g),A(e,ul(d),ul(m),Ie,Le))}}}}if(zt){let l=Tt.prox;if(_t||(null==ui?l>=si:si>l||ri!=ui)){let l=Dt[0];null!=l&&(Pt[0]=s,At[0]=r,H(l,u,a,f),Y(l,c,h),A(l,ul(s),ul(r),Ie,Le))}}}if(ei.show&&Xn)if(null!=l){let[e,t]=Fi.scales,[n,s]=Fi.match,[r,u]=l.cursor.sync.scales,a=l.cursor.drag;if(Qn=a._x,li=a._y,Qn||li){let a,f,c,h,d,{left:p,top:m,width:g,height:x}=l.select,w=l.scales[r].ori,_=l.posToVal,b=null!=e&&n(e,r),v=null!=t&&s(t,u);b&&Qn?(0==w?(a=p,f=g):(a=m,f=x),c=vl[e],h=$l(_(a,r),c,i,0),d=$l(_(a+f,r),c,i,0),di(al(h,d),ol(d-h))):di(0,i),v&&li?(1==w?(a=p,f=g):(a=m,f=x),c=vl[t],h=ql(_(a,u),c,o,0),d=ql(_(a+f,u),c,o,0),pi(al(h,d),ol(d-h))):pi(0,o)}else yi()}else{let l=ol(Ln-Fn),e=ol(On-Rn);if(1==jl.ori){let t=l;l=e,e=t}Qn=Zn.x&&l>=Zn.dist,li=Zn.y&&e>=Zn.dist;let t,n,s=Zn.uni;null!=s?Qn&&li&&(Qn=l>=s,li=e>=s,Qn||li||(e>l?li=!0:Qn=!0)):Zn.x&&Zn.y&&(Qn||li)&&(Qn=li=!0),Qn&&(0==jl.ori?(t=Gn,n=Nn):(t=In,n=jn),di(al(t,n),ol(n-t)),li||pi(0,o)),li&&(1==jl.ori?(t=Gn,n=Nn):(t=In,n=jn),pi(al(t,n),ol(n-t)),Qn||di(0,i)),Qn||li||(di(0,0),pi(0,0))}if(Zn._x=Qn,Zn._y=li,null==l){if(t){if(null!=Ri){let[l,e]=Fi.scales;Fi.values[0]=null!=l?fi(0==jl.ori?Nn:jn,l):null,Fi.values[1]=null!=e?fi(1==jl.ori?Nn:jn,e):null}Ii(f,k,Nn,jn,Ie,Le,n)}if(Et){let l=t&&Fi.setSeries,e=Tt.prox;null==ui?si>e||oi(ri,ai,!0,l):si>e?oi(null,ai,!0,l):ri!=ui&&oi(ri,ai,!0,l)}}_t&&(ie.idx=n,mi()),!1!==e&&Ci("setCursor")}k.setLegend=mi;let wi=null;function _i(l=!1){l?wi=null:(wi=el.getBoundingClientRect(),Ci("syncRect",wi))}function bi(l,e,t,n,i,o){oe._lock||Xn&&null!=l&&0==l.movementX&&0==l.movementY||(vi(l,e,t,n,i,o,0,!1,null!=l),null!=l?xi(null,!0,!0):xi(e,!0,!1))}function vi(l,e,t,n,i,o,s,r,u){if(null==wi&&_i(!1),Mt(l),null!=l)t=l.clientX-wi.left,n=l.clientY-wi.top;else{if(0>t||0>n)return Nn=-10,void(jn=-10);let[l,s]=Fi.scales,r=e.cursor.sync,[u,a]=r.values,[f,c]=r.scales,[h,d]=Fi.match,p=e.axes[0].side%2==1,m=0==jl.ori?Ie:Le,g=1==jl.ori?Ie:Le,x=p?o:i,w=p?i:o,_=p?n:t,b=p?t:n;if(t=null!=f?h(l,f)?C(u,vl[l],m,0):-10:m*(_/x),n=null!=c?d(s,c)?C(a,vl[s],g,0):-10:g*(b/w),1==jl.ori){let l=t;t=n,n=l}}!u||null!=e&&e.cursor.event.type!=f||(t>1&&Ie-1>t||(t=zl(t,Ie)),n>1&&Le-1>n||(n=zl(n,Le))),r?(Fn=t,Rn=n,[Gn,In]=oe.move(k,t,n)):(Nn=t,jn=n)}Object.defineProperty(k,"rect",{get:()=>(null==wi&&_i(!1),wi)});const ki={width:0,height:0,left:0,top:0};function yi(){ni(ki,!1)}let Mi,Si,Ti,Ei;function zi(l,e,t,n,i,o){Xn=!0,Qn=li=Zn._x=Zn._y=!1,vi(l,e,t,n,i,o,0,!0,!1),null!=l&&(Ce(h,b,Di,!1),Ii(c,k,Gn,In,Ie,Le,null));let{left:s,top:r,width:u,height:a}=ei;Mi=s,Si=r,Ti=u,Ei=a}function Di(l,e,t,n,i,o){Xn=Zn._x=Zn._y=!1,vi(l,e,t,n,i,o,0,!1,!0);let{left:s,top:r,width:u,height:a}=ei,f=u>0||a>0,c=Mi!=s||Si!=r||Ti!=u||Ei!=a;if(f&&c&&ni(ei),Zn.setScale&&f&&c){let l=s,e=u,t=r,n=a;if(1==jl.ori&&(l=r,e=a,t=s,n=u),Qn&&ii(El,fi(l,El),fi(l+e,El)),li)for(let l in vl){let e=vl[l];l!=El&&null==e.from&&e.min!=gl&&ii(l,fi(t+n,l),fi(t,l))}yi()}else oe.lock&&(oe._lock=!oe._lock,xi(e,!0,null!=l));null!=l&&(He(h,b),Ii(h,k,Nn,jn,Ie,Le,null))}function Pi(l){oe._lock||(Mt(l),xn(),yi(),null!=l&&Ii(m,k,Nn,jn,Ie,Le,null))}function Ai(){xl.forEach(ln),vt(k.width,k.height,!0)}G(x,v,Ai);const Wi={};Wi.mousedown=zi,Wi.mousemove=bi,Wi.mouseup=Di,Wi.dblclick=Pi,Wi.setSeries=(l,e,t,n)=>{-1!=(t=(0,Fi.match[2])(k,e,t))&&oi(t,n,!0,!1)},re&&(Ce(c,el,zi),Ce(f,el,bi),Ce(d,el,(l=>{Mt(l),_i(!1)})),Ce(p,el,(function(l){if(oe._lock)return;Mt(l);let e=Xn;if(Xn){let l,e,t=!0,n=!0,i=10;0==jl.ori?(l=Qn,e=li):(l=li,e=Qn),l&&e&&(t=i>=Nn||Nn>=Ie-i,n=i>=jn||jn>=Le-i),l&&t&&(Nn=Gn>Nn?0:Ie),e&&n&&(jn=In>jn?0:Le),xi(null,!0,!0),Xn=!1}Nn=-10,jn=-10,te.fill(null),xi(null,!0,!0),e&&(Xn=e)})),Ce(m,el,Pi),It.add(k),k.syncRect=_i);const Yi=k.hooks=u.hooks||{};function Ci(l,e,t){Vn?Bn.push([l,e,t]):l in Yi&&Yi[l].forEach((l=>{l.call(null,k,e,t)}))}(u.plugins||[]).forEach((l=>{for(let e in l.hooks)Yi[e]=(Yi[e]||[]).concat(l.hooks[e])}));const Hi=(l,e,t)=>t,Fi=Bl({key:null,setSeries:!1,filters:{pub:Ml,sub:Ml},scales:[El,pl[1]?pl[1].scale:null],match:[Sl,Sl,Hi],values:[null,null]},oe.sync);2==Fi.match.length&&Fi.match.push(Hi),oe.sync=Fi;const Ri=Fi.key,Gi=dt(Ri);function Ii(l,e,t,n,i,o,s){Fi.filters.pub(l,e,t,n,i,o,s)&&Gi.pub(l,e,t,n,i,o,s)}function Li(){Ci("init",u,g),gn(g||u.data,!1),Kl[El]?Kn(El,Kl[El]):xn(),wt=ei.show&&(ei.width>0||ei.height>0),xt=_t=!0,vt(u.width,u.height)}return Gi.sub(k),k.pub=function(l,e,t,n,i,o,s){Fi.filters.sub(l,e,t,n,i,o,s)&&Wi[l](null,e,t,n,i,o,s)},k.destroy=function(){Gi.unsub(k),It.delete(k),Pe.clear(),I(x,v,Ai),R.remove(),ce?.remove(),Ci("destroy")},pl.forEach(Yt),xl.forEach((function(l,e){if(l._show=l.show,l.show){let t=vl[l.scale];null==t&&(l.scale=l.side%2?pl[1].scale:El,t=vl[l.scale]);let n=t.time;l.size=bl(l.size),l.space=bl(l.space),l.rotate=bl(l.rotate),Gl(l.incrs)&&l.incrs.forEach((l=>{!Wl.has(l)&&Wl.set(l,Yl(l))})),l.incrs=bl(l.incrs||(2==t.distr?ae:n?1==hl?ke:Se:fe)),l.splits=bl(l.splits||(n&&1==t.distr?Ql:3==t.distr?Je:4==t.distr?qe:$e)),l.stroke=bl(l.stroke),l.grid.stroke=bl(l.grid.stroke),l.ticks.stroke=bl(l.ticks.stroke),l.border.stroke=bl(l.border.stroke);let i=l.values;l.values=Gl(i)&&!Gl(i[0])?bl(i):n?Gl(i)?De(Xl,ze(i,Zl)):Ll(i)?function(l,e){let t=ne(e);return(e,n)=>n.map((e=>t(l(e))))}(Xl,i):i||le:i||Be,l.filter=bl(l.filter||(3>t.distr||10!=t.log?3==t.distr&&2==t.log?tt:kl:et)),l.font=Qt(l.font),l.labelFont=Qt(l.labelFont),l._size=l.size(k,null,e,0),l._space=l._rotate=l._incrs=l._found=l._splits=l._values=null,l._size>0&&(Ct[e]=!0,l._el=D("u-axis",X))}})),_?_ instanceof HTMLElement?(_.appendChild(R),Li()):_(k,Li):Li(),k}en.assign=Bl,en.fmtNum=tl,en.rangeNum=Z,en.rangeLog=B,en.rangeAsinh=$,en.orient=pt,en.pxRatio=y,en.join=function(l,e){if(function(l){let e=l[0][0],t=e.length;for(let n=1;l.length>n;n++){let i=l[n][0];if(i.length!=t)return!1;if(i!=e)for(let l=0;t>l;l++)if(i[l]!=e[l])return!1}return!0}(l)){let e=l[0].slice();for(let t=1;l.length>t;t++)e.push(...l[t].slice(1));return function(l,e=100){const t=l.length;if(1>=t)return!0;let n=0,i=t-1;for(;i>=n&&null==l[n];)n++;for(;i>=n&&null==l[i];)i--;if(n>=i)return!0;const o=fl(1,sl((i-n+1)/e));for(let e=l[n],t=n+o;i>=t;t+=o){const n=l[t];if(null!=n){if(e>=n)return!1;e=n}}return!0}(e[0])||(e=function(l){let e=l[0],t=e.length,n=Array(t);for(let l=0;n.length>l;l++)n[l]=l;n.sort(((l,t)=>e[l]-e[t]));let i=[];for(let e=0;l.length>e;e++){let o=l[e],s=Array(t);for(let l=0;t>l;l++)s[l]=o[n[l]];i.push(s)}return i}(e)),e}let t=new Set;for(let e=0;l.length>e;e++){let n=l[e][0],i=n.length;for(let l=0;i>l;l++)t.add(n[l])}let n=[Array.from(t).sort(((l,e)=>l-e))],i=n[0].length,o=new Map;for(let l=0;i>l;l++)o.set(n[0][l],l);for(let t=0;l.length>t;t++){let s=l[t],r=s[0];for(let l=1;s.length>l;l++){let u=s[l],a=Array(i).fill(void 0),f=e?e[t][l]:1,c=[];for(let l=0;u.length>l;l++){let e=u[l],t=o.get(r[l]);null===e?0!=f&&(a[t]=e,2==f&&c.push(t)):a[t]=e}$l(a,c,i),n.push(a)}}return n},en.fmtDate=ne,en.tzDate=function(l,e){let t;return"UTC"==e||"Etc/UTC"==e?t=new Date(+l+6e4*l.getTimezoneOffset()):e==ie?t=l:(t=new Date(l.toLocaleString("en-US",{timeZone:e})),t.setMilliseconds(l.getMilliseconds())),t},en.sync=dt;{en.addGap=function(l,e,t){let n=l[l.length-1];n&&n[0]==e?n[1]=t:l.push([e,t])},en.clipGaps=wt;let l=en.paths={points:Wt};l.linear=Ft,l.stepped=function(l){const e=Q(l.align,1),t=Q(l.ascDesc,!1),n=Q(l.alignGaps,0),i=Q(l.extend,!1);return(l,o,s,r)=>pt(l,o,((u,a,f,c,h,d,p,m,g,x,w)=>{[s,r]=U(f,s,r);let _=u.pxRound,{left:b,width:v}=l.bbox,k=l=>_(d(l,c,x,m)),M=l=>_(p(l,h,w,g)),S=0==c.ori?Mt:St;const T={stroke:new Path2D,fill:null,clip:null,band:null,gaps:null,flags:1},E=T.stroke,z=c.dir*(0==c.ori?1:-1);let D=M(f[1==z?s:r]),P=k(a[1==z?s:r]),A=P,W=P;i&&-1==e&&(W=b,S(E,W,D)),S(E,P,D);for(let l=1==z?s:r;l>=s&&r>=l;l+=z){let t=f[l];if(null==t)continue;let n=k(a[l]),i=M(t);1==e?S(E,n,D):S(E,A,i),S(E,n,i),D=i,A=n}let Y=A;i&&1==e&&(Y=b+v,S(E,Y,D));let[C,H]=mt(l,o);if(null!=u.fill||0!=C){let e=T.fill=new Path2D(E),t=M(u.fillTo(l,o,u.min,u.max,C));S(e,Y,t),S(e,W,t)}if(!u.spanGaps){let i=[];i.push(..._t(a,f,s,r,z,k,n));let h=u.width*y/2,d=t||1==e?h:-h,p=t||-1==e?-h:h;i.forEach((l=>{l[0]+=d,l[1]+=p})),T.gaps=i=u.gaps(l,o,s,r,i),T.clip=wt(i,c.ori,m,g,x,w)}return 0!=H&&(T.band=2==H?[xt(l,o,s,r,E,-1),xt(l,o,s,r,E,1)]:xt(l,o,s,r,E,H)),T}))},l.bars=function(l){const e=Q((l=l||Hl).size,[.6,gl,1]),t=l.align||0,n=l.gap||0;let i=l.radius;i=null==i?[0,0]:"number"==typeof i?[i,0]:i;const o=bl(i),s=1-e[0],r=Q(e[1],gl),u=Q(e[2],1),a=Q(l.disp,Hl),f=Q(l.each,(()=>{})),{fill:c,stroke:h}=a;return(l,e,i,d)=>pt(l,e,((p,m,g,x,w,_,b,v,k,M,S)=>{let T,E,z=p.pxRound,D=t,P=n*y,A=r*y,W=u*y;0==x.ori?[T,E]=o(l,e):[E,T]=o(l,e);const Y=x.dir*(0==x.ori?1:-1);let C,H,F,R=0==x.ori?Tt:Et,G=0==x.ori?f:(l,e,t,n,i,o,s)=>{f(l,e,t,i,n,s,o)},I=Q(l.bands,Fl).find((l=>l.series[0]==e)),L=p.fillTo(l,e,p.min,p.max,null!=I?I.dir:0),O=z(b(L,w,S,k)),N=M,j=z(p.width*y),U=!1,V=null,B=null,$=null,J=null;null==c||0!=j&&null==h||(U=!0,V=c.values(l,e,i,d),B=new Map,new Set(V).forEach((l=>{null!=l&&B.set(l,new Path2D)})),j>0&&($=h.values(l,e,i,d),J=new Map,new Set($).forEach((l=>{null!=l&&J.set(l,new Path2D)}))));let{x0:q,size:K}=a;if(null!=q&&null!=K){D=1,m=q.values(l,e,i,d),2==q.unit&&(m=m.map((e=>l.posToVal(v+e*M,x.key,!0))));let t=K.values(l,e,i,d);H=2==K.unit?t[0]*M:_(t[0],x,M,v)-_(0,x,M,v),N=Rt(m,g,_,x,M,v,N),F=N-H+P}else N=Rt(m,g,_,x,M,v,N),F=N*s+P,H=N-F;1>F&&(F=0),H/2>j||(j=0),5>F&&(z=vl);let X=F>0;H=z(wl(N-F-(X?j:0),W,A)),C=(0==D?H/2:D==Y?0:H)-D*Y*((0==D?P/2:0)+(X?j/2:0));const Z={stroke:null,fill:null,clip:null,band:null,gaps:null,flags:0},ll=U?null:new Path2D;let el=null;if(null!=I)el=l.data[I.series[1]];else{let{y0:t,y1:n}=a;null!=t&&null!=n&&(g=n.values(l,e,i,d),el=t.values(l,e,i,d))}let tl=T*H,nl=E*H;for(let t=1==Y?i:d;t>=i&&d>=t;t+=Y){let n=g[t];if(null==n)continue;if(null!=el){let l=el[t]??0;if(n-l==0)continue;O=b(l,w,S,k)}let i=_(2!=x.distr||null!=a?m[t]:t,x,M,v),o=b(Q(n,L),w,S,k),s=z(i-C),r=z(fl(o,O)),u=z(al(o,O)),f=r-u;if(null!=n){let i=0>n?nl:tl,o=0>n?tl:nl;U?(j>0&&null!=$[t]&&R(J.get($[t]),s,u+sl(j/2),H,fl(0,f-j),i,o),null!=V[t]&&R(B.get(V[t]),s,u+sl(j/2),H,fl(0,f-j),i,o)):R(ll,s,u+sl(j/2),H,fl(0,f-j),i,o),G(l,e,t,s-j/2,u,H+j,f)}}return j>0?Z.stroke=U?J:ll:U||(Z._fill=0==p.width?p._fill:p._stroke??p._fill,Z.width=0),Z.fill=U?B:ll,Z}))},l.spline=function(l){return function(l,e){const t=Q(e?.alignGaps,0);return(e,n,i,o)=>pt(e,n,((s,r,u,a,f,c,h,d,p,m,g)=>{[i,o]=U(u,i,o);let x,w,_,b=s.pxRound,v=l=>b(c(l,a,m,d)),k=l=>b(h(l,f,g,p));0==a.ori?(x=kt,_=Mt,w=Pt):(x=yt,_=St,w=At);const y=a.dir*(0==a.ori?1:-1);let M=v(r[1==y?i:o]),S=M,T=[],E=[];for(let l=1==y?i:o;l>=i&&o>=l;l+=y)if(null!=u[l]){let e=v(r[l]);T.push(S=e),E.push(k(u[l]))}const z={stroke:l(T,E,x,_,w,b),fill:null,clip:null,band:null,gaps:null,flags:1},D=z.stroke;let[P,A]=mt(e,n);if(null!=s.fill||0!=P){let l=z.fill=new Path2D(D),t=k(s.fillTo(e,n,s.min,s.max,P));_(l,S,t),_(l,M,t)}if(!s.spanGaps){let l=[];l.push(..._t(r,u,i,o,y,v,t)),z.gaps=l=s.gaps(e,n,i,o,l),z.clip=wt(l,a.ori,d,p,m,g)}return 0!=A&&(z.band=2==A?[xt(e,n,i,o,D,-1),xt(e,n,i,o,D,1)]:xt(e,n,i,o,D,A)),z}))}(Gt,l)}}return en}();
/*
generated/javascript/Motn.js
*/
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
/*
motn.ksy seq fields by Kaitai source path: [ksy field, scalar width in bytes]
*/
var MOTN_KSY_FIELDS = {"/seq/0":["motn.header",0],"/types/file_header/seq/0":["file_header.ofs_sequence_table",4],"/types/file_header/seq/1":["file_header.ofs_name_table",4],"/types/file_header/seq/2":["file_header.ofs_data",4],"/types/file_header/seq/3":["file_header.attributes",4],"/types/file_header/seq/4":["file_header.check_num_entries",0],"/types/file_header/seq/5":["file_header.len_file",4],"/types/file_header/seq/6":["file_header.reserved",0],"/types/entry/seq/0":["entry.ofs_record_rel",4],"/types/entry/seq/1":["entry.ofs_extra",4],"/types/record/seq/0":["record.frame_info",2],"/types/record/seq/1":["record.rig_info",2],"/types/record/seq/2":["record.body",0],"/types/keyframed_body/seq/0":["keyframed_body.ofs_block2",2],"/types/keyframed_body/seq/1":["keyframed_body.ofs_block3",2],"/types/keyframed_body/seq/2":["keyframed_body.ofs_block4",2],"/types/keyframed_body/seq/3":["keyframed_body.ofs_block5",2],"/types/keyframed_body/seq/4":["keyframed_body.block1",0],"/types/keyframed_body/seq/5":["keyframed_body.num_inner_keys",0],"/types/keyframed_body/seq/6":["keyframed_body.pad_block3",1],"/types/keyframed_body/seq/7":["keyframed_body.check_block2_end",0],"/types/keyframed_body/seq/8":["keyframed_body.frames",0],"/types/keyframed_body/seq/9":["keyframed_body.check_block3_end",0],"/types/keyframed_body/seq/10":["keyframed_body.codes",0],"/types/keyframed_body/seq/11":["keyframed_body.pad_block5",1],"/types/keyframed_body/seq/12":["keyframed_body.check_block4_end",0],"/types/keyframed_body/seq/13":["keyframed_body.keys",0],"/types/channel_list/seq/0":["channel_list.channel_sets",0],"/types/channel_list/seq/1":["channel_list.check_block1_end",0],"/types/channel_set/seq/0":["channel_set.raw",2],"/types/channel_set/seq/1":["channel_set.check_reserved_bits",0],"/types/track_frames/seq/0":["track_frames.inner",0],"/types/track_codes/seq/0":["track_codes.packed",0],"/types/track_codes/seq/1":["track_codes.check_unused_bits",0],"/types/track_keys/seq/0":["track_keys.keys",0],"/types/key/seq/0":["key.words",2],"/types/sampled_body/seq/0":["sampled_body.len_frame",2],"/types/sampled_body/seq/1":["sampled_body.mask_bones_0_31",4],"/types/sampled_body/seq/2":["sampled_body.mask_bones_32_47",2],"/types/sampled_body/seq/3":["sampled_body.unknown_0c",2],"/types/sampled_body/seq/4":["sampled_body.check_len_frame",0],"/types/sampled_body/seq/5":["sampled_body.frames",0],"/types/sampled_frame/seq/0":["sampled_frame.root_position",2],"/types/sampled_frame/seq/1":["sampled_frame.root_rotation",2],"/types/sampled_frame/seq/2":["sampled_frame.bones",0],"/types/sampled_bone/seq/0":["sampled_bone.angles",2],"/types/prop_body/seq/0":["prop_body.unknown_04",2],"/types/prop_body/seq/1":["prop_body.unknown_06",2],"/types/prop_body/seq/2":["prop_body.num_nodes",2],"/types/prop_body/seq/3":["prop_body.unknown_0a",2],"/types/prop_body/seq/4":["prop_body.nodes",0],"/types/prop_body/seq/5":["prop_body.arrays",0],"/types/prop_node/seq/0":["prop_node.ofs_scales",2],"/types/prop_node/seq/1":["prop_node.scale",2],"/types/prop_node/seq/2":["prop_node.rotation",0],"/types/prop_node/seq/3":["prop_node.position",0],"/types/prop_angle_axis/seq/0":["prop_angle_axis.ofs_angles",2],"/types/prop_angle_axis/seq/1":["prop_angle_axis.angle",2],"/types/prop_position_axis/seq/0":["prop_position_axis.ofs_positions",2],"/types/prop_position_axis/seq/1":["prop_position_axis.position",2],"/types/prop_node_arrays/seq/0":["prop_node_arrays.check_position_array",0],"/types/prop_node_arrays/seq/1":["prop_node_arrays.check_scales_start",0],"/types/prop_node_arrays/seq/2":["prop_node_arrays.scales",2],"/types/prop_node_arrays/seq/3":["prop_node_arrays.angles",0],"/types/prop_angle_array/seq/0":["prop_angle_array.check_start",0],"/types/prop_angle_array/seq/1":["prop_angle_array.samples",2],"/types/data_section/seq/0":["data_section.records",0],"/types/data_section/seq/1":["data_section.check_data_end",0],"/types/data_section/seq/2":["data_section.trailer",0],"/types/build_stamp/seq/0":["build_stamp.text",0],"/types/name_strings/seq/0":["name_strings.names",0],"/types/name_strings/seq/1":["name_strings.check_names_end",0],"/types/name_strings/seq/2":["name_strings.padding",0],"/types/extra_region/seq/0":["extra_region.blocks",0],"/types/extra_region/seq/1":["extra_region.check_region_end",0],"/types/extra_block/seq/0":["extra_block.flags",4],"/types/extra_block/seq/1":["extra_block.unknown_04",4],"/types/extra_block/seq/2":["extra_block.unknown_08",4],"/types/extra_block/seq/3":["extra_block.commands",0],"/types/extra_block/seq/4":["extra_block.events",0],"/types/extra_block/seq/5":["extra_block.check_tail_start",0],"/types/extra_block/seq/6":["extra_block.tail",0],"/types/extra_command/seq/0":["extra_command.opcode",1],"/types/extra_command/seq/1":["extra_command.operands",0],"/types/extra_event/seq/0":["extra_event.frame",2],"/types/extra_event/seq/1":["extra_event.event_type",1],"/types/extra_event/seq/2":["extra_event.param",1],"/types/extra_event/seq/3":["extra_event.arg",0],"/types/next_block_scan/seq/0":["next_block_scan.steps",0]};
